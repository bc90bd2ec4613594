// The one place OpenGL and OSMesa headers come in, with extension prototypes: libOSMesa exports
// every GL entry point itself, so no loader is needed. Private to render/*.cc.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
