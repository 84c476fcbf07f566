#pragma once
// Text for SVG and HTML (element content and double-quoted attributes): & < > " escaped.

#include <string>

namespace ringtoss {

std::string EscapeMarkup(const std::string& text);

}  // namespace ringtoss
