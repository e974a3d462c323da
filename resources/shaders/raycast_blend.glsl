// SPDX-License-Identifier: MIT
// Extension point "blend": BlendState, blendBegin(), blendStep() (true ends the ray), blendEnd() -> colour
// over the background. Exactly one BLEND_* is defined. blendStep's `iterations` (a literal) goes to the sampling.

#if defined(BLEND_COMPOSITE)
#include "blend_composite.glsl"
#elif defined(BLEND_ISO)
#include "blend_iso.glsl"
#else
#include "blend_projection.glsl"
#endif
