#pragma once
// The one GL include of the viewer: libepoxy loads every entry point.
#include <epoxy/gl.h>
