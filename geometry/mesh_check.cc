#include "geometry/mesh_check.h"
