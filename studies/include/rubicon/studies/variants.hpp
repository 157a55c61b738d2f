#pragma once
// The variants of a study: the grid of its axes' values (or a seeded sample of it), and each
// variant as a plan: the base plan with the axes' values applied to its parsed YAML, loaded by the
// plan loader (docs/studies.md, "Variants"). An error in a variant is told at the axis value that
// caused it, in the study file.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rubicon/scenes/task_plan.hpp"
#include "rubicon/studies/study_file.hpp"

namespace rubicon::studies {

struct Variant {
    std::uint64_t id = 0;             // its place in the grid: the first axis varies slowest
    std::vector<std::size_t> choice;  // per axis, the index of its value
};

// The variants the study runs, by id: the whole grid, or `sample.count` of it drawn with its seed
// (the same on every machine).
std::vector<Variant> studyVariants(const Study& study);
Variant variantOf(const Study& study, std::uint64_t id);

// "v000042": the variant's name in the results folder and the table.
std::string variantName(std::uint64_t id);

class VariantMaker {
public:
    // Reads the base plan and checks every axis's path against it; throws InputError, located in
    // the study file (a field that is not there, with the nearest that is).
    explicit VariantMaker(const Study& study);
    ~VariantMaker();
    VariantMaker(const VariantMaker&) = delete;
    VariantMaker& operator=(const VariantMaker&) = delete;

    // Both may be called from several threads at once.
    // The variant's plan as YAML text.
    std::string text(const Variant& variant) const;
    // The variant loaded by the plan loader; throws InputError, each error that an axis's value
    // caused located at that value in the study file.
    scenes::TaskPlan load(const Variant& variant) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rubicon::studies
