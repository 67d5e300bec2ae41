#include "seiche/io/expression.hpp"

#include <muParser.h>

#include <numbers>
#include <stdexcept>

namespace seiche {

struct SpaceExpression::Impl {
  mu::Parser parser;
  double x = 0, y = 0, z = 0;
  std::string text;
};

SpaceExpression::SpaceExpression(const std::string& text) : impl_(std::make_shared<Impl>()) {
  Impl& m = *impl_;
  m.text = text;
  try {
    m.parser.DefineVar("x", &m.x);
    m.parser.DefineVar("y", &m.y);
    m.parser.DefineVar("z", &m.z);
    m.parser.DefineConst("pi", std::numbers::pi);
    m.parser.SetExpr(text);
    m.parser.Eval();  // muparser checks the syntax and the names at the first evaluation
  } catch (const mu::Parser::exception_type& e) {
    throw std::invalid_argument(e.GetMsg());
  }
}

double SpaceExpression::operator()(double x, double y, double z) const {
  Impl& m = *impl_;
  m.x = x;
  m.y = y;
  m.z = z;
  try {
    return m.parser.Eval();
  } catch (const mu::Parser::exception_type& e) {
    throw std::invalid_argument(e.GetMsg());
  }
}

const std::string& SpaceExpression::text() const { return impl_->text; }

}  // namespace seiche
