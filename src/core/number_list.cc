#include "clever/core/number_list.h"

#include <cmath>
#include <cstdlib>

#include "clever/core/error.h"

namespace clever {

std::vector<double> ParseNumberList(const std::string& text, std::size_t count,
                                    const std::string& what, const std::string& expected) {
  // Both refusals name the list as given: "<what> '<text>'<why><expected>".
  const auto refuse = [&](const std::string& why) {
    throw InputError(what + " '" + text + "'" + why + expected);
  };
  std::vector<double> v;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string tok = text.substr(start, comma == std::string::npos ? comma : comma - start);
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (tok.empty() || end != tok.c_str() + tok.size() || !std::isfinite(x)) {
      refuse(": '" + tok + "' is not a number");
    }
    v.push_back(x);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (v.size() != count) {
    refuse(" has " + std::to_string(v.size()) + " numbers");
  }
  return v;
}

}  // namespace clever
