/* A script's own header: read relative to the file that includes it, guarded against a
   second inclusion. */
#ifndef SHAPES_H
#define SHAPES_H
#include "detail/sides.h"
#define SHAPE_COUNT 3
static int perimeter(int side, int n) { return side * n; }
#endif
