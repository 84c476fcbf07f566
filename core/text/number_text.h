#pragma once
// Locale-independent number text for core's messages and files.

#include <string>

namespace ringtoss {

// Fixed notation with `decimals` digits; a value that rounds to zero prints without a sign, so
// output does not depend on rounding noise.
std::string FixedText(double value, int decimals = 6);

// The shortest text that reads back as the same double.
std::string ShortestText(double value);

}  // namespace ringtoss
