#include "rubicon/studies/study_table.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "rubicon/scenes/report.hpp"
#include "rubicon/studies/figures.hpp"

namespace rubicon::studies {

using nlohmann::ordered_json;

std::vector<std::string> tableColumns(const Study& study) {
    std::vector<std::string> columns{"variant"};
    for (const Axis& a : study.axes) columns.push_back(a.name);
    for (const Figure& f : study.collect) columns.push_back(figureColumn(f.name));
    return columns;
}

std::string studyCsv(const Study& study, const std::vector<StudyRow>& rows) {
    std::string csv;
    const std::vector<std::string> columns = tableColumns(study);
    for (std::size_t i = 0; i < columns.size(); ++i) csv += (i ? "," : "") + scenes::csvField(columns[i]);
    csv += "\n";
    for (const StudyRow& row : rows) {
        csv += variantName(row.variant.id);
        for (std::size_t k = 0; k < study.axes.size(); ++k) csv += "," + scenes::csvField(study.axes[k].values[row.variant.choice[k]].text);
        for (const std::string& figure : row.result.figures) {
            const ordered_json value = ordered_json::parse(figure);
            csv += ",";
            if (value.is_string()) csv += scenes::csvField(value.get<std::string>());
            else if (!value.is_null()) csv += value.dump();
        }
        csv += "\n";
    }
    return csv;
}

std::string studyJson(const Study& study, const std::vector<StudyRow>& rows) {
    ordered_json j;
    j["format"] = kStudyJsonFormat;
    j["study"] = study.name;
    j["study_hash"] = study.hash.hex();
    j["base"] = study.baseAxis ? ordered_json(nullptr) : ordered_json(study.baseText);
    j["axes"] = ordered_json::array();
    for (const Axis& a : study.axes) {
        ordered_json axis{{"name", a.name}, {"path", a.path}, {"values", ordered_json::array()}};
        for (const AxisValue& v : a.values) axis["values"].push_back(v.text);
        j["axes"].push_back(axis);
    }
    j["figures"] = ordered_json::array();
    for (const Figure& f : study.collect) j["figures"].push_back(figureColumn(f.name));
    if (study.sample) j["sample"] = {{"count", study.sample->count}, {"seed", study.sample->seed}};
    j["variants"] = ordered_json::array();
    for (const StudyRow& row : rows) {
        ordered_json r{{"variant", variantName(row.variant.id)}, {"values", ordered_json::object()}, {"figures", ordered_json::object()}};
        for (std::size_t k = 0; k < study.axes.size(); ++k) r["values"][study.axes[k].name] = study.axes[k].values[row.variant.choice[k]].text;
        for (std::size_t f = 0; f < study.collect.size(); ++f)
            r["figures"][figureColumn(study.collect[f].name)] = ordered_json::parse(row.result.figures[f]);
        j["variants"].push_back(r);
    }
    return j.dump(2) + "\n";
}

bool isStudyCsv(std::string_view b) { return b.starts_with("variant,"); }
bool isStudyJson(std::string_view b) { return b.starts_with(fmt::format("{{\n  \"format\": \"{}\"", kStudyJsonFormat)); }
bool isStudyPage(std::string_view b) { return b.find(kStudyPageGenerator) != std::string_view::npos; }

}  // namespace rubicon::studies
