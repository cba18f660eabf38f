# famc::widgets: Qt6 + VTK (the Qt<->VTK bridge, views, panels, charts). Depends on the codec.
file(GLOB FAMC_WIDGETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/include/famc/widgets/*.h ${CMAKE_CURRENT_SOURCE_DIR}/src/*.h)
add_library(famc_widgets STATIC ${FAMC_WIDGETS_SOURCES})
add_library(famc::widgets ALIAS famc_widgets)
set_target_properties(famc_widgets PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(famc_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(famc_widgets PUBLIC famc::codec Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets
                                          Qt6::Charts Qt6::Concurrent Qt6::PrintSupport ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS famc_widgets MODULES ${VTK_LIBRARIES})
famc_target_defaults(famc_widgets)
