#include <charconv>
#include <cctype>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "imanav/runtime/graph_spec.hpp"

namespace imanav {

namespace {

// Recursive-descent evaluator for the small arithmetic used in graph files:
// expr := term (('+'|'-') term)*, term := unary (('*'|'/'|'%') unary)*,
// unary := '-' unary | primary, primary := number | name | '(' expr ')'.
class Parser {
 public:
  Parser(const std::string& text, const std::map<std::string, double>& vars) : s_(text), vars_(vars) {}

  double parse() {
    const double v = expr();
    skip();
    if (pos_ != s_.size()) fail("unexpected '" + std::string(1, s_[pos_]) + "'");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw std::invalid_argument("bad expression '" + s_ + "': " + why);
  }
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool eat(char c) {
    skip();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  double expr() {
    double v = term();
    for (;;) {
      if (eat('+')) v += term();
      else if (eat('-')) v -= term();
      else return v;
    }
  }
  double term() {
    double v = unary();
    for (;;) {
      if (eat('*')) {
        v *= unary();
      } else if (eat('/')) {
        const double d = unary();
        if (d == 0) fail("division by zero");
        v /= d;
      } else if (eat('%')) {
        const double d = unary();
        if (d == 0) fail("modulo by zero");
        v = std::fmod(v, d);
      } else {
        return v;
      }
    }
  }
  // Nesting (parentheses, signs) is bounded so that a hostile expression
  // cannot overflow the stack of this recursive parser.
  static constexpr int kMaxDepth = 200;
  struct Nesting {
    explicit Nesting(Parser& p) : parser(p) {
      if (++parser.depth_ > kMaxDepth) parser.fail("nested deeper than " + std::to_string(kMaxDepth) + " levels");
    }
    ~Nesting() { --parser.depth_; }
    Parser& parser;
  };

  double unary() {
    const Nesting nesting(*this);
    if (eat('-')) return -unary();
    if (eat('+')) return unary();
    return primary();
  }
  double primary() {
    skip();
    if (eat('(')) {
      const double v = expr();
      if (!eat(')')) fail("missing ')'");
      return v;
    }
    if (pos_ >= s_.size()) fail("unexpected end");
    const char c = s_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      double v = 0.0;
      const char* begin = s_.data() + pos_;
      const auto [end, ec] = std::from_chars(begin, s_.data() + s_.size(), v);
      if (ec == std::errc::result_out_of_range) fail("number out of the double range");
      if (ec != std::errc()) fail("bad number");
      pos_ += static_cast<std::size_t>(end - begin);
      return v;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::size_t start = pos_;
      while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) ++pos_;
      const std::string name = s_.substr(start, pos_ - start);
      auto it = vars_.find(name);
      if (it == vars_.end()) fail("unknown variable '" + name + "'");
      return it->second;
    }
    fail("unexpected '" + std::string(1, c) + "'");
  }

  const std::string& s_;
  const std::map<std::string, double>& vars_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

double evaluateExpression(const std::string& expr, const std::map<std::string, double>& vars) {
  return Parser(expr, vars).parse();
}

}  // namespace imanav
