// Recursive-descent parser and evaluator for the scene's formulas of t.
// Grammar: expr = term {(+|-) term}; term = unary {(*|/) unary}; unary = [-|+] power;
//          power = atom [^ unary]; atom = number | t | pi | name(args) | (expr).
#include "sphflume/expression.hpp"

#include <cctype>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

namespace sph {

struct Expression::Node {
  std::function<double(double)> eval;
};

namespace {

using NodePtr = std::shared_ptr<const Expression::Node>;

NodePtr make(std::function<double(double)> f) { return std::make_shared<Expression::Node>(Expression::Node{std::move(f)}); }

class Parser {
 public:
  explicit Parser(const std::string& s) : s_(s) {}

  NodePtr parseAll() {
    // Parsing, evaluating and freeing a formula all recurse once per level of nesting or per
    // operator: bounded here, a formula can never overflow the stack.
    if (s_.size() > kMaxLength) fail("is longer than " + std::to_string(kMaxLength) + " characters");
    NodePtr n = expr();
    skipSpace();
    if (pos_ != s_.size()) fail("unexpected '" + std::string(1, s_[pos_]) + "'");
    return n;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    const std::string shown = s_.size() > 80 ? s_.substr(0, 77) + "..." : s_;
    throw std::invalid_argument("formula \"" + shown + "\": " + what + " at character " + std::to_string(pos_ + 1));
  }
  void skipSpace() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool accept(char c) {
    skipSpace();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }

  NodePtr expr() {
    NodePtr left = term();
    for (;;) {
      if (accept('+')) {
        NodePtr r = term();
        left = make([left, r](double t) { return left->eval(t) + r->eval(t); });
      } else if (accept('-')) {
        NodePtr r = term();
        left = make([left, r](double t) { return left->eval(t) - r->eval(t); });
      } else {
        return left;
      }
    }
  }
  NodePtr term() {
    NodePtr left = unary();
    for (;;) {
      if (accept('*')) {
        NodePtr r = unary();
        left = make([left, r](double t) { return left->eval(t) * r->eval(t); });
      } else if (accept('/')) {
        NodePtr r = unary();
        left = make([left, r](double t) { return left->eval(t) / r->eval(t); });
      } else {
        return left;
      }
    }
  }
  NodePtr unary() {  // every recursion (parentheses, signs, powers) passes here
    struct Level {
      int& depth;
      ~Level() { --depth; }
    } level{++depth_};
    if (depth_ > kMaxDepth) fail("nests deeper than " + std::to_string(kMaxDepth) + " levels");
    if (accept('-')) {
      NodePtr a = unary();
      return make([a](double t) { return -a->eval(t); });
    }
    accept('+');
    return power();
  }
  NodePtr power() {
    NodePtr base = atom();
    if (accept('^')) {
      NodePtr e = unary();
      return make([base, e](double t) { return std::pow(base->eval(t), e->eval(t)); });
    }
    return base;
  }
  NodePtr atom() {
    skipSpace();
    if (pos_ >= s_.size()) fail("expression ends too early");
    const char c = s_[pos_];
    if (accept('(')) {
      NodePtr n = expr();
      if (!accept(')')) fail("missing ')'");
      return n;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(c))) return named();
    fail("unexpected '" + std::string(1, c) + "'");
  }
  NodePtr number() {
    const char* begin = s_.c_str() + pos_;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) fail("bad number");
    pos_ += static_cast<size_t>(end - begin);
    return make([v](double) { return v; });
  }
  NodePtr named() {
    const size_t start = pos_;
    while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) ++pos_;
    const std::string name = s_.substr(start, pos_ - start);
    if (name == "t") return make([](double t) { return t; });
    if (name == "pi") return make([](double) { return M_PI; });
    if (!accept('(')) fail("unknown name '" + name + "' (use t, pi or a function such as sin(...))");
    std::vector<NodePtr> args{expr()};
    while (accept(',')) args.push_back(expr());
    if (!accept(')')) fail("missing ')' after the arguments of " + name);
    return call(name, args);
  }
  NodePtr call(const std::string& name, const std::vector<NodePtr>& a) {
    using F1 = double (*)(double);
    static const std::pair<const char*, F1> unaryFns[] = {
        {"sin", std::sin},   {"cos", std::cos},   {"tan", std::tan},   {"exp", std::exp},   {"log", std::log},
        {"sqrt", std::sqrt}, {"abs", std::fabs},  {"tanh", std::tanh}, {"sinh", std::sinh}, {"cosh", std::cosh}};
    for (const auto& [fname, fn] : unaryFns) {
      if (name != fname) continue;
      if (a.size() != 1) fail(name + " takes one argument");
      NodePtr x = a[0];
      F1 f = fn;
      return make([x, f](double t) { return f(x->eval(t)); });
    }
    if (name == "min" || name == "max") {
      if (a.size() != 2) fail(name + " takes two arguments");
      NodePtr x = a[0], y = a[1];
      if (name == "min") return make([x, y](double t) { return std::min(x->eval(t), y->eval(t)); });
      return make([x, y](double t) { return std::max(x->eval(t), y->eval(t)); });
    }
    fail("unknown function '" + name + "'");
  }

  static constexpr size_t kMaxLength = 1000;
  static constexpr int kMaxDepth = 100;
  const std::string& s_;
  size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

Expression::Expression() : root_(make([](double) { return 0.0; })), text_("0") {}

Expression Expression::parse(const std::string& text) {
  Expression e;
  e.root_ = Parser(text).parseAll();
  e.text_ = text;
  return e;
}

double Expression::operator()(double t) const { return root_->eval(t); }

}  // namespace sph
