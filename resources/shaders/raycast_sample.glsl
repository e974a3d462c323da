// SPDX-License-Identifier: MIT
// Extension point "sample": the value the user sees at a (deformed) position y, and its gradient.
// Values are TF texture coordinates, linear in data units.

float volumeValue(vec3 x)
{
    return textureLod(u_volume, x, 0.0).r * u_valueScale + u_valueOffset;
}

// Central differences of V at x from six volume fetches, per mm along the box axes (without neighbour textures).
vec3 centralDifferences(vec3 x)
{
    vec3 dx = vec3(u_gradDelta.x, 0.0, 0.0);
    vec3 dy = vec3(0.0, u_gradDelta.y, 0.0);
    vec3 dz = vec3(0.0, 0.0, u_gradDelta.z);
    return vec3(volumeValue(x + dx) - volumeValue(x - dx),
                volumeValue(x + dy) - volumeValue(x - dy),
                volumeValue(x + dz) - volumeValue(x - dz)) * u_gradScale;
}

#ifdef DEFORM
// V'(y) = V(phi^-1(y)); phi^-1 as DisplacementField::inverse (DESIGN.md, core/deform/inversestart.h): iteration 1
// adds the inverse start s read at y, iterations 2..k are Newton steps (newtonStep). `iterations` is always a literal
// (INVERSE_ITERATIONS, or 0 outside the deformed cells' bounds, where u = 0, s = 0 and C = 0 make x = y and the
// rest gradient exact: core/raycast/deformedsampling.h). GLSL inlines every call, so each literal compiles to its
// own unrolled code without per-sample branching (loops with a per-pixel trip count, zero where the cell does not
// move, measured slower on llvmpipe: README.md, "Measured").
uniform sampler3D u_corrB;
uniform sampler3D u_corrC;
uniform sampler3D u_start;
#ifdef NEIGHBOURS
uniform sampler3D u_neighPlus;
uniform sampler3D u_neighMinus;
#endif

vec3 fieldCoord(vec3 x)
{
    return x * u_fieldScale + u_fieldOffset;
}

// One Newton step towards phi(x) = y, as DisplacementField::newtonStep: the eight corner nodes of the cell that
// holds x (texelFetch), u there and its exact derivative (a column is zero along an axis where x lies beyond the
// grid, where u is clamped). a: u at x with C[0][0] in w, trilinear from the same corners.
vec3 newtonStep(vec3 y, vec3 x, out vec4 a)
{
    ivec3 n = textureSize(u_field, 0);
    vec3 gRaw = x * vec3(n - 1);
    vec3 g = clamp(gRaw, vec3(0.0), vec3(n - 1));
    ivec3 i0 = min(ivec3(floor(g)), n - 2);
    vec3 f = g - vec3(i0);
    vec4 c000 = texelFetch(u_field, i0, 0);
    vec4 c100 = texelFetch(u_field, i0 + ivec3(1, 0, 0), 0);
    vec4 c010 = texelFetch(u_field, i0 + ivec3(0, 1, 0), 0);
    vec4 c110 = texelFetch(u_field, i0 + ivec3(1, 1, 0), 0);
    vec4 c001 = texelFetch(u_field, i0 + ivec3(0, 0, 1), 0);
    vec4 c101 = texelFetch(u_field, i0 + ivec3(1, 0, 1), 0);
    vec4 c011 = texelFetch(u_field, i0 + ivec3(0, 1, 1), 0);
    vec4 c111 = texelFetch(u_field, i0 + ivec3(1, 1, 1), 0);
    vec4 x00 = mix(c000, c100, f.x), x10 = mix(c010, c110, f.x);
    vec4 x01 = mix(c001, c101, f.x), x11 = mix(c011, c111, f.x);
    a = mix(mix(x00, x10, f.y), mix(x01, x11, f.y), f.z);
    vec3 dx = mix(mix(c100.xyz - c000.xyz, c110.xyz - c010.xyz, f.y), mix(c101.xyz - c001.xyz, c111.xyz - c011.xyz, f.y), f.z);
    vec3 dy = mix(x10.xyz - x00.xyz, x11.xyz - x01.xyz, f.z);
    vec3 dz = mix(x01.xyz, x11.xyz, f.y) - mix(x00.xyz, x10.xyz, f.y);
    // In texture units: u_tex = u_mm * u_fieldToTex, and one node step is 1 / (n - 1) of the texture.
    vec3 inGrid = step(vec3(0.0), gRaw) * step(gRaw, vec3(n - 1)) * vec3(n - 1);
    mat3 j = mat3(1.0) + mat3(dx * u_fieldToTex * inGrid.x, dy * u_fieldToTex * inGrid.y, dz * u_fieldToTex * inGrid.z);
    vec3 r = x + a.xyz * u_fieldToTex - y;
    float det = determinant(j);
    return abs(det) > 1e-12 ? x - inverse(j) * r : y - a.xyz * u_fieldToTex;
}

// x = phi^-1(y); lastArg: where the last iteration read its field (y after the start alone); a: the last u
// sample (u in mm, C[0][0]).
vec3 restPosition(vec3 y, int iterations, out vec3 lastArg, out vec4 a)
{
    vec3 x = y;
    lastArg = y;
    a = vec4(0.0);
    if (iterations > 0)
        x = y + textureLod(u_start, fieldCoord(y), 0.0).xyz * u_fieldToTex;
    for (int i = 1; i < iterations; ++i) {
        lastArg = x;
        x = newtonStep(y, x, a);
    }
    return x;
}

vec3 restPosition(vec3 y)
{
    vec3 lastArg;
    vec4 a;
    return restPosition(y, INVERSE_ITERATIONS, lastArg, a);
}

float insideBox(vec3 x)
{
    return float(all(greaterThanEqual(x, vec3(0.0))) && all(lessThanEqual(x, vec3(1.0))));
}

float sampleValue(vec3 y, int iterations, out vec3 x, out float inside)
{
    vec3 lastArg;
    vec4 a;
    x = restPosition(y, iterations, lastArg, a);
    inside = insideBox(x);
    return volumeValue(x);
}

// Central differences at the rest position x, per mm along the box axes.
vec3 restGradient(vec3 x, out float value)
{
#ifdef NEIGHBOURS
    vec4 plus = textureLod(u_neighPlus, x, 0.0);
    vec3 minus = textureLod(u_neighMinus, x, 0.0).rgb;
    value = plus.r * u_valueScale + u_valueOffset;
    return (plus.gba - minus) * (u_valueScale * u_gradScale);
#else
    value = volumeValue(x);
    return centralDifferences(x);
#endif
}

// In deformed space: g + C g with C = J^-T - I interpolated at lastArg (render/displacementtexture.h packs it).
vec3 deformedGradient(vec3 g, int iterations, vec3 lastArg, vec4 a)
{
    if (iterations == 0)
        return g;
    vec3 p = fieldCoord(lastArg);
    if (iterations == 1)
        a = textureLod(u_field, p, 0.0); // no iteration read u: C[0][0] lives with it
    vec4 b = textureLod(u_corrB, p, 0.0);
    vec4 c = textureLod(u_corrC, p, 0.0);
    mat3 corr = mat3(vec3(a.w, b.z, c.y), vec3(b.x, b.w, c.z), vec3(b.y, c.x, c.w));
    return g + corr * g;
}

float sampleValueGradient(vec3 y, int iterations, out vec3 x, out float inside, out vec3 gradient)
{
    vec3 lastArg;
    vec4 a;
    x = restPosition(y, iterations, lastArg, a);
    inside = insideBox(x);
    float v;
    gradient = deformedGradient(restGradient(x, v), iterations, lastArg, a);
    return v;
}

vec3 gradientOf(vec3 y)
{
    vec3 x;
    float inside;
    vec3 g;
    sampleValueGradient(y, INVERSE_ITERATIONS, x, inside, g);
    return g;
}
#define HAVE_SAMPLE_VALUE_GRADIENT
#elif defined(NEIGHBOURS)
// render/neighbourtextures.h: V(p) and V(p +- one texel) along each axis from two fetches.
uniform sampler3D u_neighPlus;
uniform sampler3D u_neighMinus;

vec3 restPosition(vec3 y)
{
    return y;
}

float sampleValue(vec3 y, int iterations, out vec3 x, out float inside)
{
    x = y;
    inside = 1.0;
    return volumeValue(y);
}

float sampleValueGradient(vec3 y, int iterations, out vec3 x, out float inside, out vec3 gradient)
{
    x = y;
    inside = 1.0;
    vec4 plus = textureLod(u_neighPlus, y, 0.0);
    vec3 minus = textureLod(u_neighMinus, y, 0.0).rgb;
    gradient = (plus.gba - minus) * (u_valueScale * u_gradScale);
    return plus.r * u_valueScale + u_valueOffset;
}

vec3 gradientOf(vec3 y)
{
    return (textureLod(u_neighPlus, y, 0.0).gba - textureLod(u_neighMinus, y, 0.0).rgb) * (u_valueScale * u_gradScale);
}
#define HAVE_SAMPLE_VALUE_GRADIENT
#else
vec3 restPosition(vec3 y)
{
    return y;
}

float sampleValue(vec3 y, int iterations, out vec3 x, out float inside)
{
    x = y;
    inside = 1.0;
    return volumeValue(y);
}

vec3 gradientOf(vec3 x)
{
    return centralDifferences(x);
}
#endif

#ifndef HAVE_SAMPLE_VALUE_GRADIENT
float sampleValueGradient(vec3 y, int iterations, out vec3 x, out float inside, out vec3 gradient)
{
    float v = sampleValue(y, iterations, x, inside);
    gradient = gradientOf(x);
    return v;
}
#endif
