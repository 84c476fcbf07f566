#pragma once
// JSON text for the files and objects ringtoss writes (RFC 8259): strings with every control
// byte escaped, so a name or message from a file cannot break a line of JSON; numbers that read
// back as the same double, and null for what is not a number.

#include <Eigen/Core>
#include <string>
#include <string_view>

namespace ringtoss {

std::string JsonQuote(std::string_view text);
// The shortest text that reads back as the same double; "null" for NaN or infinity.
std::string JsonNumber(double value);
// "[a, b, c]" of JsonNumber()s.
std::string JsonArray(const Eigen::VectorXd& values);

}  // namespace ringtoss
