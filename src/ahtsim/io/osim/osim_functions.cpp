#include "ahtsim/io/osim/osim_functions.h"

#include <cmath>
#include <cstring>

#include "ahtsim/io/osim/osim_text.h"

namespace ahtsim::io::osim {
namespace {

bool is_function_type(const char* name) {
  static const char* kKnown[] = {"Constant", "LinearFunction", "PolynomialFunction", "SimmSpline",
                                 "NaturalCubicSpline", "MultiplierFunction", "Sine", "GCVSpline",
                                 "PiecewiseLinearFunction", "PiecewiseConstantFunction", "StepFunction",
                                 "MultivariatePolynomialFunction", "FunctionBasedBushingForce"};
  for (const char* k : kKnown)
    if (std::strcmp(name, k) == 0) return true;
  const size_t n = std::strlen(name);
  return n > 8 && std::strcmp(name + n - 8, "Function") == 0;
}

// OpenSim's GCVSpline properties (OpenSim/Common/GCVSpline.cpp): half_order, error_variance
// (default 0), x, y, weights, coefficients. Checked here so that errors name the element;
// which of them define the function: numerics/scalar_function.h.
ScalarFunction read_gcv_spline(const XmlDocument& doc, const pugi::xml_node& e) {
  ScalarFunction f;
  f.kind = FunctionKind::kGcvSpline;
  const double half_order = doc.number(e, "half_order", 0.0);
  if (half_order != std::floor(half_order) || half_order < 1 || half_order > 4)
    doc.fail(e, "<half_order> must be 1 (linear), 2 (cubic), 3 (quintic) or 4 (heptic), not " + number_text(half_order));
  f.half_order = static_cast<int>(half_order);
  f.error_variance = doc.number(e, "error_variance", 0.0);
  f.x = doc.numbers(e, "x");
  f.y = doc.numbers(e, "y");
  f.coefficients = doc.numbers(e, "coefficients");
  f.weights = doc.numbers(e, "weights");
  const size_t n = f.x.size(), order = 2 * static_cast<size_t>(f.half_order);
  if (n < order)
    doc.fail(e, "a GCVSpline of half_order " + std::to_string(f.half_order) + " needs at least " +
                    std::to_string(order) + " <x> values, the file gives " + std::to_string(n));
  for (size_t i = 1; i < n; ++i)
    if (!(f.x[i] > f.x[i - 1])) doc.fail(e, "<x> must increase strictly (value " + std::to_string(i + 1) + ")");
  auto as_many = [&](const std::vector<double>& v, const char* what) {
    if (!v.empty() && v.size() != n)
      doc.fail(e, std::string("<") + what + "> holds " + std::to_string(v.size()) + " values for " + std::to_string(n) +
                      " <x> values");
  };
  as_many(f.y, "y");
  as_many(f.coefficients, "coefficients");
  as_many(f.weights, "weights");
  if (f.y.empty() && f.coefficients.empty()) doc.fail(e, "a GCVSpline needs its data points <y> or its <coefficients>");
  return f;
}

ScalarFunction read_element(const XmlDocument& doc, const pugi::xml_node& e) {
  const std::string type = e.name();
  ScalarFunction f;
  if (type == "Constant") {
    f = ScalarFunction::constant(doc.required_number(e, "value"));
  } else if (type == "LinearFunction") {
    f.kind = FunctionKind::kLinear;
    f.coefficients = doc.numbers(e, "coefficients");
    if (f.coefficients.size() != 2) doc.fail(e, "<coefficients> must hold two numbers (slope, intercept)");
  } else if (type == "PolynomialFunction") {
    f.kind = FunctionKind::kPolynomial;
    f.coefficients = doc.numbers(e, "coefficients");
    if (f.coefficients.empty()) doc.fail(e, "<coefficients> must hold at least one number");
  } else if (type == "SimmSpline" || type == "NaturalCubicSpline") {
    f.kind = type == "SimmSpline" ? FunctionKind::kSimmSpline : FunctionKind::kNaturalCubicSpline;
    f.coefficients.clear();
    f.x = doc.numbers(e, "x");
    f.y = doc.numbers(e, "y");
    if (f.x.size() < 2 || f.x.size() != f.y.size())
      doc.fail(e, "a spline needs at least two points and as many <x> as <y> values (" + std::to_string(f.x.size()) +
                      " x, " + std::to_string(f.y.size()) + " y)");
    for (size_t i = 1; i < f.x.size(); ++i)
      if (!(f.x[i] > f.x[i - 1])) doc.fail(e, "<x> must increase strictly (value " + std::to_string(i) + ")");
  } else if (type == "Sine") {
    f.kind = FunctionKind::kSine;
    f.coefficients = {doc.number(e, "amplitude", 1.0), doc.number(e, "omega", 1.0), doc.number(e, "phase", 0.0),
                      doc.number(e, "offset", 0.0)};
  } else if (type == "MultiplierFunction") {
    f.kind = FunctionKind::kMultiplier;
    f.coefficients = {doc.number(e, "scale", 1.0)};
    auto inner = read_function(doc, e, "function");
    if (!inner) doc.fail(e, "a MultiplierFunction needs the function it scales");
    f.inner = {*inner};
  } else if (type == "GCVSpline") {
    f = read_gcv_spline(doc, e);
  } else {
    doc.fail(e, "unsupported function type " + type +
                    " (supported: Constant, LinearFunction, PolynomialFunction, SimmSpline, NaturalCubicSpline, "
                    "MultiplierFunction, Sine, GCVSpline)");
  }
  return f;
}

}  // namespace

std::optional<ScalarFunction> read_function(const XmlDocument& doc, const pugi::xml_node& owner, const char* property) {
  // OpenSim 4: <Type name="property"> as a direct child.
  for (pugi::xml_node c = owner.first_child(); c; c = c.next_sibling())
    if (c.type() == pugi::node_element && std::string(c.name()) != property &&
        std::string(c.attribute("name").value()) == property && is_function_type(c.name()))
      return read_element(doc, c);
  // Wrapped: <property><Type>…</Type></property> (OpenSim 3.3, optional properties in 4).
  const pugi::xml_node wrapper = owner.child(property);
  if (!wrapper) return std::nullopt;
  for (pugi::xml_node c = wrapper.first_child(); c; c = c.next_sibling())
    if (c.type() == pugi::node_element) return read_element(doc, c);
  return std::nullopt;
}

void write_function(pugi::xml_node parent, const ScalarFunction& f, const char* name) {
  const auto& a = f.coefficients;
  auto add = [](pugi::xml_node n, const char* prop, const std::string& text) { n.append_child(prop).text().set(text.c_str()); };
  switch (f.kind) {
    case FunctionKind::kConstant: {
      auto n = parent.append_child("Constant");
      n.append_attribute("name") = name;
      add(n, "value", number_text(a[0]));
      break;
    }
    case FunctionKind::kLinear:
    case FunctionKind::kPolynomial: {
      auto n = parent.append_child(f.kind == FunctionKind::kLinear ? "LinearFunction" : "PolynomialFunction");
      n.append_attribute("name") = name;
      add(n, "coefficients", numbers_text(a));
      break;
    }
    case FunctionKind::kSimmSpline:
    case FunctionKind::kNaturalCubicSpline: {
      auto n = parent.append_child(f.kind == FunctionKind::kSimmSpline ? "SimmSpline" : "NaturalCubicSpline");
      n.append_attribute("name") = name;
      add(n, "x", numbers_text(f.x));
      add(n, "y", numbers_text(f.y));
      break;
    }
    case FunctionKind::kSine: {
      auto n = parent.append_child("Sine");
      n.append_attribute("name") = name;
      add(n, "amplitude", number_text(a[0]));
      add(n, "omega", number_text(a[1]));
      add(n, "phase", number_text(a[2]));
      add(n, "offset", number_text(a[3]));
      break;
    }
    case FunctionKind::kGcvSpline: {
      auto n = parent.append_child("GCVSpline");
      n.append_attribute("name") = name;
      add(n, "half_order", std::to_string(f.half_order));
      add(n, "error_variance", number_text(f.error_variance));
      add(n, "x", numbers_text(f.x));
      if (!f.y.empty()) add(n, "y", numbers_text(f.y));
      if (!f.weights.empty()) add(n, "weights", numbers_text(f.weights));
      if (!f.coefficients.empty()) add(n, "coefficients", numbers_text(a));
      break;
    }
    case FunctionKind::kMultiplier: {
      auto n = parent.append_child("MultiplierFunction");
      n.append_attribute("name") = name;
      write_function(n, f.inner.at(0), "function");
      add(n, "scale", number_text(a[0]));
      break;
    }
  }
}

}  // namespace ahtsim::io::osim
