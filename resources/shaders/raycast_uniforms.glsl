// SPDX-License-Identifier: MIT
// Uniforms of one frame; their meaning is documented on RayFrame (core/raycast/rayframe.h).

// Ray generation, in volume texture coordinates; distances along rays are world millimetres.
uniform vec2 u_viewport;
uniform vec3 u_eye;
uniform vec3 u_forward;
uniform vec3 u_right;
uniform vec3 u_up;
uniform float u_rightLen2;
uniform float u_upLen2;
uniform bool u_ortho;
uniform vec3 u_boundsMin;
uniform vec3 u_boundsMax;
uniform vec4 u_clipPlane;
uniform float u_step;

// Volume: texel value -> TF texture coordinate.
uniform sampler3D u_volume;
uniform float u_valueScale;
uniform float u_valueOffset;
uniform sampler1D u_tf;

// Shading.
uniform vec3 u_gradDelta;
uniform vec3 u_gradScale;
uniform vec3 u_lightDir;
uniform vec4 u_material; // ambient, diffuse, specular, specular power

// Empty-space skipping. u_occupancy's red channel: each brick's Chebyshev distance / 255 to the nearest brick
// that may show something; green: for MIP and MinIP a bound on the brick's sample values, for the average a
// constant brick's quantised value (render/occupancytexture.h).
uniform sampler3D u_occupancy;
uniform vec3 u_brickScale; // texture -> brick coordinates
uniform vec3 u_occScale;   // brick coordinates -> occupancy texture coordinates
uniform ivec3 u_extremeVoxel; // MIP: a voxel holding the volume's largest value, MinIP: its smallest

// Deformation: u(x) in mm on a node grid spanning the box.
uniform sampler3D u_field;
uniform vec3 u_fieldScale; // texture -> field texture coordinates (node centres)
uniform vec3 u_fieldOffset;
uniform vec3 u_fieldToTex; // mm -> texture units

uniform float u_iso; // isosurface threshold as a TF texture coordinate
uniform vec3 u_background;

const float ERT_THRESHOLD = 1.0 - 1.0 / 255.0; // VTK 9.1's early ray termination
