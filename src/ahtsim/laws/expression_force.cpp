#include "ahtsim/laws/expression_force.h"

#include <muParser.h>

#include "ahtsim/error.h"

namespace ahtsim::laws {
namespace {
mu::value_type step(mu::value_type x) { return x >= 0 ? 1.0 : 0.0; }
}  // namespace

struct CompiledExpression::Impl {
  mu::Parser parser;
  mutable double q = 0.0, qdot = 0.0;
};

CompiledExpression::CompiledExpression(const std::string& expression, const std::string& origin)
    : impl_(std::make_unique<Impl>()) {
  try {
    impl_->parser.DefineVar("q", &impl_->q);
    impl_->parser.DefineVar("qdot", &impl_->qdot);
    impl_->parser.DefineFun("step", step);
    impl_->parser.SetExpr(expression);
    impl_->parser.Eval();  // parses now, so errors surface at load time
  } catch (const mu::Parser::exception_type& e) {
    throw Error(origin + ": expression \"" + expression + "\": " + e.GetMsg() + " (at position " +
                std::to_string(e.GetPos()) + ")");
  }
}

CompiledExpression::~CompiledExpression() = default;

double CompiledExpression::operator()(double q, double qdot) const {
  impl_->q = q;
  impl_->qdot = qdot;
  return impl_->parser.Eval();
}

}  // namespace ahtsim::laws
