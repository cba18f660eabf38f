// OpenGL entry points for the player. Choice: the GL 3.3 core functions are declared by
// <GL/glcorearb.h> with GL_GLEXT_PROTOTYPES and resolved at link time against libGL (GLVND/Mesa
// export every core entry point), so there is no loader; GLFW is told not to include GL headers.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
