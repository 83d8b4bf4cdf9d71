#include "imanav/base/config_node.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace imanav {

namespace {

SourceLocation locate(const std::shared_ptr<const std::string>& file, const YAML::Mark& mark) {
  SourceLocation loc;
  loc.file = file;
  if (mark.line >= 0) {
    loc.line = mark.line + 1;
    loc.column = mark.column + 1;
  }
  return loc;
}

// Limits that keep a hostile file from exhausting the stack or the memory:
// yaml-cpp shares the node of an alias, the tree made here copies it, so
// nested aliases ("billion laughs") would expand exponentially.
constexpr std::size_t kMaxNodes = 1'000'000;
constexpr int kMaxDepth = 256;
constexpr std::uintmax_t kMaxFileBytes = 64u << 20;

class Converter {
 public:
  explicit Converter(std::shared_ptr<const std::string> file) : file_(std::move(file)) {}

  ConfigNodePtr convert(const YAML::Node& node, int depth) {
    const SourceLocation where = locate(file_, node.Mark());
    if (++nodes_ > kMaxNodes) {
      throw ConfigError(where, "the YAML document expands to more than " + std::to_string(kMaxNodes) + " nodes",
                        "aliases (*name) copy what their anchor holds; nest them less");
    }
    if (depth > kMaxDepth) {
      throw ConfigError(where, "the YAML document nests deeper than " + std::to_string(kMaxDepth) + " levels");
    }
    switch (node.Type()) {
      case YAML::NodeType::Scalar:
        return ConfigNode::makeScalar(node.Scalar(), where, node.Tag() == "!");
      case YAML::NodeType::Sequence: {
        auto seq = ConfigNode::makeSequence(where);
        for (const auto& item : node) seq->append(convert(item, depth + 1));
        return seq;
      }
      case YAML::NodeType::Map: {
        auto map = ConfigNode::makeMap(where);
        for (const auto& kv : node) {
          if (!kv.first.IsScalar()) {
            throw ConfigError(locate(file_, kv.first.Mark()), "map keys must be plain strings");
          }
          // set() appends, so duplicate keys stay visible for validation.
          map->set(kv.first.Scalar(), convert(kv.second, depth + 1), locate(file_, kv.first.Mark()));
        }
        return map;
      }
      case YAML::NodeType::Null:
      case YAML::NodeType::Undefined:
      default:
        return ConfigNode::makeNull(where);
    }
  }

 private:
  std::shared_ptr<const std::string> file_;
  std::size_t nodes_ = 0;
};

ConfigNodePtr parse(const std::string& text, const std::shared_ptr<const std::string>& file) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(locate(file, e.mark), "YAML syntax error: " + e.msg,
                      "check indentation, colons and quotes around this position");
  }
  return Converter(file).convert(doc, 0);
}

}  // namespace

ConfigNodePtr ConfigNode::makeNull(SourceLocation where) {
  auto n = std::make_shared<ConfigNode>();
  n->kind_ = Kind::Null;
  n->location_ = std::move(where);
  return n;
}

ConfigNodePtr ConfigNode::makeScalar(std::string value, SourceLocation where, bool quoted) {
  auto n = std::make_shared<ConfigNode>();
  n->kind_ = Kind::Scalar;
  n->scalar_ = std::move(value);
  n->quoted_ = quoted;
  n->location_ = std::move(where);
  return n;
}

ConfigNodePtr ConfigNode::makeSequence(SourceLocation where) {
  auto n = std::make_shared<ConfigNode>();
  n->kind_ = Kind::Sequence;
  n->location_ = std::move(where);
  return n;
}

ConfigNodePtr ConfigNode::makeMap(SourceLocation where) {
  auto n = std::make_shared<ConfigNode>();
  n->kind_ = Kind::Map;
  n->location_ = std::move(where);
  return n;
}

ConfigNodePtr ConfigNode::loadFile(const std::string& path) {
  const SourceLocation where = SourceLocation::in(path);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw ConfigError(where, "file not found",
                      "check the path (relative paths are taken from the current directory or the including file)");
  }
  if (!std::filesystem::is_regular_file(path, ec)) throw ConfigError(where, "not a regular file", "name a YAML file");
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxFileBytes) {
    throw ConfigError(where, "file of " + std::to_string(size) + " bytes is larger than the " +
                                 std::to_string(kMaxFileBytes) + " bytes accepted for a YAML file");
  }
  std::ifstream in(path);
  if (!in) throw ConfigError(where, "cannot open file", "check the file permissions");
  std::stringstream buf;
  buf << in.rdbuf();
  return parse(buf.str(), std::make_shared<const std::string>(path));
}

ConfigNodePtr ConfigNode::loadString(const std::string& text, const std::string& origin) {
  return parse(text, std::make_shared<const std::string>(origin));
}

ConfigNodePtr ConfigNode::get(const std::string& key) const {
  const Entry* e = entry(key);
  return e ? e->value : nullptr;
}

const ConfigNode::Entry* ConfigNode::entry(const std::string& key) const {
  for (auto it = entries_.rbegin(); it != entries_.rend(); ++it) {
    if (it->key == key) return &*it;
  }
  return nullptr;
}

void ConfigNode::set(const std::string& key, ConfigNodePtr value, SourceLocation key_location) {
  if (kind_ != Kind::Map) {
    kind_ = Kind::Map;
    scalar_.clear();
    items_.clear();
  }
  entries_.push_back({key, std::move(key_location), std::move(value)});
}

bool ConfigNode::erase(const std::string& key) {
  const auto before = entries_.size();
  std::erase_if(entries_, [&](const Entry& e) { return e.key == key; });
  return entries_.size() != before;
}

ConfigNodePtr ConfigNode::clone() const {
  auto n = std::make_shared<ConfigNode>(*this);
  for (auto& item : n->items_) item = item->clone();
  for (auto& e : n->entries_) e.value = e.value->clone();
  return n;
}

ConfigNodePtr ConfigNode::merge(const ConfigNodePtr& base, const ConfigNodePtr& overlay) {
  if (!base) return overlay ? overlay->clone() : nullptr;
  if (!overlay) return base->clone();
  if (!base->isMap() || !overlay->isMap()) return overlay->clone();
  auto out = base->clone();
  for (const auto& e : overlay->entries()) {
    const Entry* existing = out->entry(e.key);
    if (existing) {
      auto merged = merge(existing->value, e.value);
      for (auto& oe : out->entries_) {
        if (oe.key == e.key) {
          oe.value = merged;
          oe.key_location = e.key_location;
        }
      }
      // Keep a single entry for merged keys.
      bool seen = false;
      std::erase_if(out->entries_, [&](const Entry& x) {
        if (x.key != e.key) return false;
        if (!seen) {
          seen = true;
          return false;
        }
        return true;
      });
    } else {
      out->entries_.push_back({e.key, e.key_location, e.value->clone()});
    }
  }
  return out;
}

namespace {
void emit(const ConfigNode& n, YAML::Emitter& out) {
  switch (n.kind()) {
    case ConfigNode::Kind::Null:
      out << YAML::Null;
      break;
    case ConfigNode::Kind::Scalar:
      out << n.scalar();
      break;
    case ConfigNode::Kind::Sequence:
      out << YAML::BeginSeq;
      for (const auto& i : n.items()) emit(*i, out);
      out << YAML::EndSeq;
      break;
    case ConfigNode::Kind::Map:
      out << YAML::BeginMap;
      for (const auto& e : n.entries()) {
        out << YAML::Key << e.key << YAML::Value;
        emit(*e.value, out);
      }
      out << YAML::EndMap;
      break;
  }
}
}  // namespace

std::string ConfigNode::toYaml() const {
  YAML::Emitter out;
  emit(*this, out);
  return std::string(out.c_str()) + "\n";
}

std::string ConfigNode::kindName() const {
  switch (kind_) {
    case Kind::Null: return "null";
    case Kind::Scalar: return "scalar";
    case Kind::Sequence: return "list";
    case Kind::Map: return "map";
  }
  return "?";
}

}  // namespace imanav
