#include "geometry/shapes.h"
