/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* GL_POINTS, flat-shaded: each primitive takes its provoking vertex's colour (distinct per-vertex colours make the choice visible); drawn plain at sub-pixel offsets, rotated 17 degrees, mirrored and scaled down (see prim_common.h). */
#define PRIM_MODE GL_POINTS
#define PRIM_SHADE GL_FLAT
#include "../prim_common.h"
