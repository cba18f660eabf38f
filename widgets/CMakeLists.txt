# famc::widgets: Qt6 + VTK (the Qt<->VTK bridge, views, panels, charts). Depends on the codec and
# on famc::inspector_core (core/: the logic that needs no widgets, QtCore only).
# One folder per concern under src/; public headers in include/famc/widgets/.
add_subdirectory(core)
add_library(famc_widgets STATIC)
target_sources(famc_widgets PRIVATE  # view/
  src/view/animation_view.cpp src/view/cluster_borders.cpp src/view/comparison_views.cpp
  src/view/key_translation.cpp src/view/key_translation.h src/view/surface_format.cpp
  src/view/vertex_picker.cpp src/view/viewpoint.cpp src/view/vtk_view_widget.cpp)
target_sources(famc_widgets PRIVATE  # window/
  src/window/animation_loader.cpp src/window/animation_opener.cpp src/window/error_box.cpp
  src/window/error_box.h src/window/inspector_status_bar.cpp src/window/inspector_window.cpp
  src/window/inspector_window_menus.cpp src/window/recent_files.cpp
  src/window/shortcut_cheat_sheet.cpp)
target_sources(famc_widgets PRIVATE  # encode/
  src/encode/chunk_bar_widget.cpp src/encode/encode_controller.cpp src/encode/encode_panel.cpp
  src/encode/live_encoding.cpp src/encode/readouts_panel.cpp)
target_sources(famc_widgets PRIVATE  # heatmap/
  src/heatmap/heatmap.cpp src/heatmap/heatmap_panel.cpp src/heatmap/heatmap_presenter.cpp)
target_sources(famc_widgets PRIVATE  # timeline/
  src/timeline/error_curve_strip.cpp src/timeline/timeline_widget.cpp)
target_sources(famc_widgets PRIVATE  # inspection/
  src/inspection/error_histogram.cpp src/inspection/rd_chart.cpp
  src/inspection/vertex_info_panel.cpp)
target_sources(famc_widgets PRIVATE  # export/
  src/export/decoded_export.cpp src/export/report_collect.cpp src/export/report_figures.cpp
  src/export/report_internal.h src/export/report_pdf.cpp src/export/report_write.cpp
  src/export/screenshot_export.cpp src/export/session_export.cpp)
# Public headers (listed so that AUTOMOC sees every Q_OBJECT and IDEs show them).
target_sources(famc_widgets PRIVATE
  include/famc/widgets/animation_loader.h include/famc/widgets/animation_opener.h
  include/famc/widgets/animation_view.h include/famc/widgets/chunk_bar_widget.h
  include/famc/widgets/cluster_borders.h include/famc/widgets/comparison_views.h
  include/famc/widgets/decoded_export.h include/famc/widgets/encode_controller.h
  include/famc/widgets/encode_panel.h include/famc/widgets/error_curve_strip.h
  include/famc/widgets/error_histogram.h include/famc/widgets/heatmap.h
  include/famc/widgets/heatmap_panel.h include/famc/widgets/heatmap_presenter.h
  include/famc/widgets/inspector_status_bar.h include/famc/widgets/inspector_window.h
  include/famc/widgets/live_encoding.h include/famc/widgets/rd_chart.h
  include/famc/widgets/readouts_panel.h include/famc/widgets/recent_files.h
  include/famc/widgets/report.h include/famc/widgets/screenshot_export.h
  include/famc/widgets/session_export.h include/famc/widgets/shortcut_cheat_sheet.h
  include/famc/widgets/surface_format.h include/famc/widgets/timeline_widget.h
  include/famc/widgets/vertex_info_panel.h include/famc/widgets/vertex_picker.h
  include/famc/widgets/viewpoint.h include/famc/widgets/vtk_view_widget.h)
add_library(famc::widgets ALIAS famc_widgets)
set_target_properties(famc_widgets PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(famc_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(famc_widgets PUBLIC famc::codec famc::inspector_core Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets
                                          Qt6::Charts Qt6::Concurrent Qt6::PrintSupport ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS famc_widgets MODULES ${VTK_LIBRARIES})
famc_target_defaults(famc_widgets)
