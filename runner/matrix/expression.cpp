#include "runner/matrix/expression.hpp"

#include <cctype>
#include <cmath>
#include <map>

namespace dssi::runner::matrix {
namespace {

bool is_name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_name_char(char c) {
  // '[' and ']' for list indices in key paths: scene.loads[0].fy.sine.frequency
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '[' || c == ']';
}

const std::map<std::string, double (*)(double)>& unary_functions() {
  static const std::map<std::string, double (*)(double)> f{
      {"sqrt", [](double x) { return std::sqrt(x); }},   {"exp", [](double x) { return std::exp(x); }},
      {"log", [](double x) { return std::log(x); }},     {"log10", [](double x) { return std::log10(x); }},
      {"abs", [](double x) { return std::fabs(x); }},    {"floor", [](double x) { return std::floor(x); }},
      {"ceil", [](double x) { return std::ceil(x); }},   {"round", [](double x) { return std::round(x); }}};
  return f;
}
bool is_binary_function(const std::string& n) { return n == "min" || n == "max" || n == "pow"; }

// Recursive descent: sum := product (('+'|'-') product)*; product := power (('*'|'/') power)*;
// power := '-' power | atom ('^' power)?.
class Parser {
 public:
  Parser(const std::string& text, const NameLookup* lookup) : s_(text), lookup_(lookup) {}

  Value parse() {
    Value v = sum();
    skip();
    if (i_ != s_.size()) fail("unexpected '" + s_.substr(i_, 1) + "'");
    return v;
  }
  std::vector<std::string> names;

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw ExpressionError("in expression '" + s_ + "' at character " + std::to_string(i_ + 1) + ": " + why);
  }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(char c) {
    skip();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  double num(const Value& v, const char* op) const {
    if (const double* d = std::get_if<double>(&v)) return *d;
    fail(std::string("text '") + std::get<std::string>(v) + "' used in " + op);
  }
  Value sum() {
    Value v = product();
    for (;;) {
      if (eat('+')) v = num(v, "'+'") + num(product(), "'+'");
      else if (eat('-')) v = num(v, "'-'") - num(product(), "'-'");
      else return v;
    }
  }
  Value product() {
    Value v = power();
    for (;;) {
      if (eat('*')) v = num(v, "'*'") * num(power(), "'*'");
      else if (eat('/')) v = num(v, "'/'") / num(power(), "'/'");
      else return v;
    }
  }
  // unary minus binds looser than '^' (-2^2 = -4), and the exponent may carry its own sign
  Value power() {
    if (eat('-')) return -num(power(), "unary '-'");
    if (eat('+')) return num(power(), "unary '+'");
    Value base = atom();
    if (eat('^')) return std::pow(num(base, "'^'"), num(power(), "'^'"));
    return base;
  }
  Value atom() {
    skip();
    if (i_ >= s_.size()) fail("expression ends early");
    if (eat('(')) {
      Value v = sum();
      if (!eat(')')) fail("expected ')'");
      return v;
    }
    const char c = s_[i_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      std::size_t used = 0;
      const double v = std::stod(s_.substr(i_), &used);
      i_ += used;
      return v;
    }
    if (!is_name_start(c)) fail("unexpected '" + std::string(1, c) + "'");
    const std::size_t start = i_;
    while (i_ < s_.size() && is_name_char(s_[i_])) ++i_;
    const std::string name = s_.substr(start, i_ - start);
    skip();
    if (i_ < s_.size() && s_[i_] == '(') {
      ++i_;
      const Value a = sum();
      if (is_binary_function(name)) {
        if (!eat(',')) fail(name + "() takes two arguments");
        const Value b = sum();
        if (!eat(')')) fail("expected ')'");
        const double x = num(a, name.c_str()), y = num(b, name.c_str());
        return name == "min" ? std::fmin(x, y) : name == "max" ? std::fmax(x, y) : std::pow(x, y);
      }
      if (!eat(')')) fail("expected ')'");
      const auto f = unary_functions().find(name);
      if (f == unary_functions().end()) fail("unknown function '" + name + "'");
      return f->second(num(a, name.c_str()));
    }
    names.push_back(name);
    if (!lookup_) return 1.0;  // only collecting names
    if (auto v = (*lookup_)(name)) return *v;
    fail("unknown name '" + name + "'");
  }

  const std::string& s_;
  const NameLookup* lookup_;
  std::size_t i_ = 0;
};

}  // namespace

Value evaluate(const std::string& text, const NameLookup& lookup) {
  Parser p(text, &lookup);
  return p.parse();
}

std::vector<std::string> names_in(const std::string& text) {
  Parser p(text, nullptr);
  try {
    p.parse();
  } catch (const ExpressionError&) {
    // a syntax error is reported when the expression is evaluated
  }
  return p.names;
}

}  // namespace dssi::runner::matrix
