# IFC++ (Debian's libifcplusplus-dev, 0~git20190402.13744d5) and the Carve library it tessellates
# with: no pkg-config or CMake files ship with it. Defines the IMPORTED target IFCPP::IFCPP. Its
# headers are SYSTEM: they put names in the global namespace and warn under rubicon's flags, and
# only interchange/src/ifc_model.cpp may include them (docs/design/ifc-import-research.md).
find_path(IFCPP_INCLUDE_DIR ifcpp/model/BuildingModel.h)
find_library(IFCPP_LIBRARY NAMES IfcPlusPlus PATH_SUFFIXES ifcplusplus)
find_library(IFCPP_CARVE_LIBRARY NAMES carve PATH_SUFFIXES ifcplusplus)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(IFCPP REQUIRED_VARS IFCPP_INCLUDE_DIR IFCPP_LIBRARY IFCPP_CARVE_LIBRARY)
if(IFCPP_FOUND AND NOT TARGET IFCPP::IFCPP)
  add_library(IFCPP::IFCPP INTERFACE IMPORTED)
  target_include_directories(IFCPP::IFCPP SYSTEM INTERFACE ${IFCPP_INCLUDE_DIR})
  target_link_libraries(IFCPP::IFCPP INTERFACE ${IFCPP_LIBRARY} ${IFCPP_CARVE_LIBRARY})
endif()
mark_as_advanced(IFCPP_INCLUDE_DIR IFCPP_LIBRARY IFCPP_CARVE_LIBRARY)
