#pragma once
#define TRIANGLE_SIDES 3
#define SQUARE_SIDES 4
