#pragma once
// What rubicon checks in an IFC file's STEP text itself, before IFC++ reads it (IFC++ reports
// neither an empty nor a truncated file, and after loading says IFC4 whatever the file says):
// that it is a whole STEP file, its FILE_SCHEMA, and the line of each entity, so that a message
// about an element points at its record.

#include <string>
#include <unordered_map>

#include "rubicon/engine/diagnostics.hpp"

namespace rubicon::interchange::ifc {

// The schema a file declares, when it is one the reader reads: "IFC2X3" or "IFC4". An empty
// file, one that is not STEP, one cut short (no END-ISO-10303-21;), one without FILE_SCHEMA and
// one of another schema (IFC4X1, IFC4X3, ...) are located errors; the result is then empty.
std::string checkStepFile(const std::shared_ptr<const SourceText>& source, Diagnostics& diagnostics);

// Where each entity's record starts (#12= ...), by its step id.
std::unordered_map<int, SourceLocation> entityLocations(const std::shared_ptr<const SourceText>& source);

}  // namespace rubicon::interchange::ifc
