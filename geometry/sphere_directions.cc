#include "geometry/sphere_directions.h"
