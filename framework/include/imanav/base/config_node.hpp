#pragma once
// A YAML document as a tree that remembers where every value came from
// (file:line:column), survives merging of included files and command-line
// overrides, and keeps duplicate keys visible so they can be reported.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "imanav/base/config_error.hpp"

namespace imanav {

class ConfigNode;
using ConfigNodePtr = std::shared_ptr<ConfigNode>;

class ConfigNode {
 public:
  enum class Kind { Null, Scalar, Sequence, Map };

  struct Entry {
    std::string key;
    SourceLocation key_location;
    ConfigNodePtr value;
  };

  static ConfigNodePtr makeNull(SourceLocation where);
  static ConfigNodePtr makeScalar(std::string value, SourceLocation where, bool quoted = false);
  static ConfigNodePtr makeSequence(SourceLocation where);
  static ConfigNodePtr makeMap(SourceLocation where);

  // Parses a YAML file / text; syntax errors throw ConfigError with location.
  static ConfigNodePtr loadFile(const std::string& path);
  static ConfigNodePtr loadString(const std::string& text, const std::string& origin);

  Kind kind() const { return kind_; }
  bool isNull() const { return kind_ == Kind::Null; }
  bool isScalar() const { return kind_ == Kind::Scalar; }
  bool isSequence() const { return kind_ == Kind::Sequence; }
  bool isMap() const { return kind_ == Kind::Map; }
  const SourceLocation& location() const { return location_; }

  // Scalars.
  const std::string& scalar() const { return scalar_; }
  bool quoted() const { return quoted_; }
  void setScalar(std::string v) { scalar_ = std::move(v); }

  // Sequences.
  const std::vector<ConfigNodePtr>& items() const { return items_; }
  void append(ConfigNodePtr item) { items_.push_back(std::move(item)); }

  // Maps (entries in document order; duplicates kept).
  const std::vector<Entry>& entries() const { return entries_; }
  ConfigNodePtr get(const std::string& key) const;  // last entry with that key, or null
  const Entry* entry(const std::string& key) const;
  void set(const std::string& key, ConfigNodePtr value, SourceLocation key_location);
  bool erase(const std::string& key);

  ConfigNodePtr clone() const;

  // Deep merge: maps merge key by key (overlay wins), everything else is
  // replaced by the overlay.
  static ConfigNodePtr merge(const ConfigNodePtr& base, const ConfigNodePtr& overlay);

  // Plain YAML text of this tree (for resolved-config dumps).
  std::string toYaml() const;

  std::string kindName() const;

 private:
  Kind kind_ = Kind::Null;
  SourceLocation location_;
  std::string scalar_;
  bool quoted_ = false;
  std::vector<ConfigNodePtr> items_;
  std::vector<Entry> entries_;
};

}  // namespace imanav
