#pragma once
/// A comma-separated list of numbers from a command line or a key's text, e.g. "0.1,-0.2,0.3".
#include <cstddef>
#include <string>
#include <vector>

namespace clever {

/// Exactly `count` finite numbers separated by commas. Throws clever::InputError naming `what`
/// (e.g. "--crop"), the text, the bad item and `expected` (e.g. " (expected x,y,z,yaw ...)").
std::vector<double> ParseNumberList(const std::string& text, std::size_t count,
                                    const std::string& what, const std::string& expected);

}  // namespace clever
