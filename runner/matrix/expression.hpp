#pragma once
// Arithmetic expressions of a matrix's `derive:` entries, such as "0.2 * fn.natural_frequency_fft"
// or "5e-5 * sqrt(1500 / count)". Numbers, + - * / ^, parentheses, unary minus, the functions
// sqrt exp log log10 abs floor ceil round min max pow, and names (letters, digits, '_', '.', '[' and ']').
// A bare name may also stand for text (a prerequisite's state file), which is then the value.
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace dssi::runner::matrix {

using Value = std::variant<double, std::string>;

struct ExpressionError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Looks a name up; std::nullopt when it is unknown.
using NameLookup = std::function<std::optional<Value>(const std::string&)>;

// Evaluates `text`; throws ExpressionError for a syntax error, an unknown name or text used in
// arithmetic.
Value evaluate(const std::string& text, const NameLookup& lookup);

// The names an expression refers to, in order of appearance (functions excluded).
std::vector<std::string> names_in(const std::string& text);

}  // namespace dssi::runner::matrix
