#include "geometry/vertex_cones.h"
