/* Includes itself, with no include guard. */
#include "pp_include_too_deep.h"
