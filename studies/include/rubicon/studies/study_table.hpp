#pragma once
// A study's table, a row per variant (its axes' values and the figures collected), as CSV, as
// JSON and as an HTML page (docs/studies.md, "The table"): the same bytes from the same results,
// however many workers made them and wherever they ran.

#include <string>
#include <string_view>
#include <vector>

#include "rubicon/studies/study_folder.hpp"
#include "rubicon/studies/variants.hpp"

namespace rubicon::studies {

struct StudyRow {
    Variant variant;
    VariantResult result;
};

inline constexpr std::string_view kStudyJsonFormat = "rubicon study 1";
inline constexpr std::string_view kStudyPageGenerator = "<meta name=\"generator\" content=\"rubicon study\">";

// The header: variant, then the axes' names, then the figures' columns.
std::vector<std::string> tableColumns(const Study& study);
std::string studyCsv(const Study& study, const std::vector<StudyRow>& rows);
std::string studyJson(const Study& study, const std::vector<StudyRow>& rows);
// The table (sortable by any column), makespan against cost with the Pareto front marked, and the
// effect of each axis (each figure's mean per value of the axis).
std::string studyPage(const Study& study, const std::vector<StudyRow>& rows);

// Whether an existing file is one of these (for the output policy: rubicon's own, replaceable).
bool isStudyCsv(std::string_view firstBytes);
bool isStudyJson(std::string_view firstBytes);
bool isStudyPage(std::string_view firstBytes);

}  // namespace rubicon::studies
