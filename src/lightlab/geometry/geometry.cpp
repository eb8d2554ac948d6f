#include "lightlab/geometry/mesh.h"
