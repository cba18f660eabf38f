# famc::inspector_core: the inspector's logic that needs no widgets, on QtCore and the codec only:
# the InspectionSession model, heatmap values and ranges, screenshot names and sidecars, the
# report's HTML text. Its tests (tests/inspector_core, label inspector_core) need no display.
add_library(famc_inspector_core STATIC)
target_sources(famc_inspector_core PRIVATE
  src/heatmap_values.cpp src/inspection_session.cpp src/report_html.cpp src/screenshot_name.cpp
  src/screenshot_sidecar.cpp src/viewpoint.cpp)
# Public headers (listed so that AUTOMOC sees every Q_OBJECT and IDEs show them).
target_sources(famc_inspector_core PRIVATE
  include/famc/widgets/core/encode_outcome.h include/famc/widgets/core/heatmap_values.h
  include/famc/widgets/core/inspection_session.h include/famc/widgets/core/report_html.h
  include/famc/widgets/core/screenshot_sidecar.h include/famc/widgets/core/viewpoint.h)
add_library(famc::inspector_core ALIAS famc_inspector_core)
set_target_properties(famc_inspector_core PROPERTIES AUTOMOC ON)
target_include_directories(famc_inspector_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(famc_inspector_core PUBLIC famc::codec Qt6::Core)
famc_target_defaults(famc_inspector_core)
