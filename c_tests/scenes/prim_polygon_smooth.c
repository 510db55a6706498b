/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* GL_POLYGON, smooth-shaded with a distinct colour at every vertex; drawn plain at sub-pixel offsets, rotated 17 degrees, mirrored and scaled down (see prim_common.h). */
#define PRIM_MODE GL_POLYGON
#define PRIM_SHADE GL_SMOOTH
#include "../prim_common.h"
