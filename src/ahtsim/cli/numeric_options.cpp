#include "ahtsim/cli/numeric_options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace ahtsim::cli {

std::optional<double> parse_finite(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v) || errno == ERANGE && std::fabs(v) > 1) return std::nullopt;
  return v;
}

namespace {

CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        return parse_finite(value) ? std::string() : "'" + value + "' is not a finite number";
      },
      "", "FINITE");
}

CLI::Validator signed_number(bool zero_allowed) {
  return CLI::Validator(
      [zero_allowed](std::string& value) -> std::string {
        const std::optional<double> v = parse_finite(value);
        if (!v) return "'" + value + "' is not a finite number";
        if (zero_allowed ? *v >= 0 : *v > 0) return std::string();
        return value + " must be " + (zero_allowed ? "zero or positive" : "positive");
      },
      "", zero_allowed ? "FINITE_NONNEGATIVE" : "FINITE_POSITIVE");
}

// CLI11 names its PositiveNumber / NonNegativeNumber ranges only by their description.
bool deactivate(CLI::Option& option, const std::string& description) {
  for (int i = 0;; ++i) {
    CLI::Validator* v = nullptr;
    try {
      v = option.get_validator(i);
    } catch (const CLI::OptionNotFound&) {
      return false;
    }
    if (v->get_active() && v->get_description() == description) {
      v->active(false);
      return true;
    }
  }
}

}  // namespace

void check_numeric_options(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    if (option->get_type_name().find("FLOAT") == std::string::npos) continue;
    if (deactivate(*option, "POSITIVE"))
      option->check(signed_number(false));
    else if (deactivate(*option, "NONNEGATIVE"))
      option->check(signed_number(true));
    else
      option->check(finite_number());
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) check_numeric_options(*sub);
}

}  // namespace ahtsim::cli
