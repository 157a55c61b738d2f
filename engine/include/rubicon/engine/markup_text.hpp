#pragma once
// Text from an input made safe inside HTML, SVG and XML, as element text or a quoted attribute:
// the report and viewer pages, a study's page, an MS Project file.

#include <string>
#include <string_view>

namespace rubicon {

// '&', '<', '>', '"' and '\'' as their character references; the rest is kept.
std::string markupEscaped(std::string_view text);

}  // namespace rubicon
