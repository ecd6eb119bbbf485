#pragma once
// Formulas of time t written in scenes, e.g. "0.1*sin(2*pi*t/1.5)*min(t/3,1)".
#include <memory>
#include <string>

namespace sph {

class Expression {
 public:
  Expression();  // the constant 0
  // Throws std::invalid_argument naming the position of the first error.
  static Expression parse(const std::string& text);
  double operator()(double t) const;
  const std::string& text() const { return text_; }

  struct Node;

 private:
  std::shared_ptr<const Node> root_;
  std::string text_;
};

}  // namespace sph
