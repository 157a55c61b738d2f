// Text from an input inside HTML, SVG and XML (markup_text.hpp): the report's and the study's
// pages and the MS Project export all escape through it.
#include <gtest/gtest.h>

#include "rubicon/engine/markup_text.hpp"

using rubicon::markupEscaped;

TEST(MarkupText, EveryCharacterThatEndsTextOrAnAttributeIsAReference) {
    EXPECT_EQ(markupEscaped(R"(<a href="x">Tom & Jerry's</a>)"), "&lt;a href=&quot;x&quot;&gt;Tom &amp; Jerry&#39;s&lt;/a&gt;");
}

TEST(MarkupText, OtherTextIsKeptByteForByte) {
    const std::string text = "W-1 \xc3\xa9tage 2 \xe2\x80\x94 50 %";
    EXPECT_EQ(markupEscaped(text), text);
    EXPECT_EQ(markupEscaped(""), "");
    EXPECT_EQ(markupEscaped("&amp;"), "&amp;amp;") << "escaped again, never taken as already escaped";
}
