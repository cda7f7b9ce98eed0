#include "clever/core/number_list.h"

#include <cmath>
#include <cstdlib>

#include "clever/core/error.h"

namespace clever {

std::vector<double> ParseNumberList(const std::string& text, std::size_t count,
                                    const std::string& what, const std::string& expected) {
  std::vector<double> v;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string tok = text.substr(start, comma == std::string::npos ? comma : comma - start);
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (tok.empty() || end != tok.c_str() + tok.size() || !std::isfinite(x)) {
      throw InputError(what + " '" + text + "': '" + tok + "' is not a number" + expected);
    }
    v.push_back(x);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (v.size() != count) {
    throw InputError(what + " '" + text + "' has " + std::to_string(v.size()) + " numbers" +
                     expected);
  }
  return v;
}

}  // namespace clever
