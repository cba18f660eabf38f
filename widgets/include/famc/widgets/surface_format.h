// famc/widgets/surface_format.h: the OpenGL surface format VTK needs inside Qt6 widgets.
#pragma once

namespace famc::widgets {

// Sets QSurfaceFormat's default to OpenGL 3.2 core, depth 24, stencil 8, no multisampling.
// Call once, before constructing the QApplication. Not thread-safe.
void SetDefaultSurfaceFormat();

}  // namespace famc::widgets
