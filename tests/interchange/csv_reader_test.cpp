// The CSV reader (RFC 4180): quoting, line breaks, the byte order mark, and every cell's place.
#include <gtest/gtest.h>

#include "rubicon/interchange/csv_reader.hpp"

using namespace rubicon;
using interchange::readCsv;

namespace {

std::shared_ptr<const SourceText> source(std::string text) { return std::make_shared<const SourceText>(SourceText{"t.csv", std::move(text)}); }

std::vector<std::vector<std::string>> texts(const interchange::CsvTable& table) {
    std::vector<std::vector<std::string>> out;
    for (const auto& record : table.records) {
        out.emplace_back();
        for (const auto& cell : record.cells) out.back().push_back(cell.text);
    }
    return out;
}

TEST(CsvReader, QuotedFieldsHoldCommasQuotesAndLineBreaks) {
    Diagnostics d;
    const auto table = readCsv(source("a,b,c\n\"x, y\",\"say \"\"hi\"\"\",\"two\nlines\"\n"), d);
    ASSERT_FALSE(d.hasErrors()) << d.formatAll();
    EXPECT_EQ(texts(table), (std::vector<std::vector<std::string>>{{"a", "b", "c"}, {"x, y", "say \"hi\"", "two\nlines"}}));
    EXPECT_TRUE(table.records[1].cells[0].quoted);
    EXPECT_EQ(table.records[1].number, 2u);
}

TEST(CsvReader, CrLfAndAByteOrderMarkAndAMissingLastLineBreak) {
    Diagnostics d;
    const auto table = readCsv(source("\xEF\xBB\xBFid,mass_t\r\nA,1\r\n\r\nB,2"), d);
    ASSERT_FALSE(d.hasErrors()) << d.formatAll();
    EXPECT_EQ(texts(table), (std::vector<std::vector<std::string>>{{"id", "mass_t"}, {"A", "1"}, {"B", "2"}}));
    EXPECT_EQ(table.records[2].number, 3u) << "a blank line is no row";
    // Each cell is located by its line and column (in code points).
    EXPECT_EQ(table.records[0].cells[1].where.line, 1u);
    EXPECT_EQ(table.records[0].cells[1].where.column, 4u);
    EXPECT_EQ(table.records[2].cells[1].where.line, 4u);
    EXPECT_EQ(table.records[2].cells[1].where.column, 3u);
}

TEST(CsvReader, OldMacLineEndsEndRecordsToo) {
    Diagnostics d;
    const auto table = readCsv(source("a,b\r1,2\r"), d);
    ASSERT_FALSE(d.hasErrors()) << d.formatAll();
    EXPECT_EQ(texts(table), (std::vector<std::vector<std::string>>{{"a", "b"}, {"1", "2"}}));
    EXPECT_EQ(table.records[1].cells[1].where.line, 2u);
    EXPECT_EQ(table.records[1].cells[1].where.column, 3u);
}

TEST(CsvReader, AnEmptyLastFieldAndEmptyQuotedFieldsAreFields) {
    Diagnostics d;
    const auto table = readCsv(source("a,b,c\n1,,\n\"\",\"\",x\n"), d);
    ASSERT_FALSE(d.hasErrors()) << d.formatAll();
    EXPECT_EQ(texts(table), (std::vector<std::vector<std::string>>{{"a", "b", "c"}, {"1", "", ""}, {"", "", "x"}}));
}

TEST(CsvReader, ColumnsAfterAMultiLineFieldAreLocatedOnTheirOwnLine) {
    Diagnostics d;
    const auto table = readCsv(source("a,b\n\"one\ntwo\",é,\n"), d);
    ASSERT_TRUE(d.hasErrors());
    // 'é' is one code point: the third field starts at column 8 of line 3.
    EXPECT_NE(d.formatAll().find("t.csv:3:8: error: row 2 has 3 fields, the header 2"), std::string::npos) << d.formatAll();
}

TEST(CsvReader, BadQuotingIsLocated) {
    Diagnostics stray, after, open;
    readCsv(source("a,b\nx\"y,1\n"), stray);
    EXPECT_NE(stray.formatAll().find("t.csv:2:2: error: a quote inside a field that is not quoted"), std::string::npos) << stray.formatAll();
    readCsv(source("a,b\n\"x\"y,1\n"), after);
    EXPECT_NE(after.formatAll().find("t.csv:2:4: error: text after a quoted field's closing quote"), std::string::npos) << after.formatAll();
    readCsv(source("a,b\n1,\"never closed\n"), open);
    EXPECT_NE(open.formatAll().find("t.csv:2:3: error: this quoted field is never closed"), std::string::npos) << open.formatAll();
}

}  // namespace
