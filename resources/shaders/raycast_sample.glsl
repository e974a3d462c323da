// SPDX-License-Identifier: MIT
// Extension point "sample": the value the user sees at a (deformed) position y, and its gradient.
// Values are TF texture coordinates, linear in data units.

float volumeValue(vec3 x)
{
    return textureLod(u_volume, x, 0.0).r * u_valueScale + u_valueOffset;
}

#ifdef DEFORM
// V'(y) = V(phi^-1(y)); phi^-1 by the fixed-point iteration x <- y - u(x) from x = y (DESIGN.md).
vec3 displacement(vec3 x)
{
    return textureLod(u_field, x * u_fieldScale + u_fieldOffset, 0.0).xyz * u_fieldToTex;
}

vec3 restPosition(vec3 y)
{
    vec3 x = y;
    for (int i = 0; i < INVERSE_ITERATIONS; ++i)
        x = y - displacement(x);
    return x;
}

float sampleValue(vec3 y, out vec3 x, out float inside)
{
    x = restPosition(y);
    inside = float(all(greaterThanEqual(x, vec3(0.0))) && all(lessThanEqual(x, vec3(1.0))));
    return volumeValue(x);
}

// Central differences in deformed space: each neighbour's rest position is one fixed-point step warm-started
// from x +- d, which is already converged to far below a texel for a smooth field.
float deformedValue(vec3 y, vec3 x, vec3 d)
{
    return volumeValue(y + d - displacement(x + d));
}

vec3 gradientAt(vec3 y, vec3 x)
{
    vec3 dx = vec3(u_gradDelta.x, 0.0, 0.0);
    vec3 dy = vec3(0.0, u_gradDelta.y, 0.0);
    vec3 dz = vec3(0.0, 0.0, u_gradDelta.z);
    return vec3(deformedValue(y, x, dx) - deformedValue(y, x, -dx),
                deformedValue(y, x, dy) - deformedValue(y, x, -dy),
                deformedValue(y, x, dz) - deformedValue(y, x, -dz)) * u_gradScale;
}
#elif defined(NEIGHBOURS)
// render/neighbourtextures.h: V(p) and V(p +- one texel) along each axis from two fetches.
uniform sampler3D u_neighPlus;
uniform sampler3D u_neighMinus;

vec3 restPosition(vec3 y)
{
    return y;
}

float sampleValue(vec3 y, out vec3 x, out float inside)
{
    x = y;
    inside = 1.0;
    return volumeValue(y);
}

float sampleValueGradient(vec3 y, out vec3 x, out float inside, out vec3 gradient)
{
    x = y;
    inside = 1.0;
    vec4 plus = textureLod(u_neighPlus, y, 0.0);
    vec3 minus = textureLod(u_neighMinus, y, 0.0).rgb;
    gradient = (plus.gba - minus) * (u_valueScale * u_gradScale);
    return plus.r * u_valueScale + u_valueOffset;
}

vec3 gradientAt(vec3 y, vec3 x)
{
    return (textureLod(u_neighPlus, x, 0.0).gba - textureLod(u_neighMinus, x, 0.0).rgb) * (u_valueScale * u_gradScale);
}
#define HAVE_SAMPLE_VALUE_GRADIENT
#else
vec3 restPosition(vec3 y)
{
    return y;
}

float sampleValue(vec3 y, out vec3 x, out float inside)
{
    x = y;
    inside = 1.0;
    return volumeValue(y);
}

vec3 gradientAt(vec3 y, vec3 x)
{
    vec3 dx = vec3(u_gradDelta.x, 0.0, 0.0);
    vec3 dy = vec3(0.0, u_gradDelta.y, 0.0);
    vec3 dz = vec3(0.0, 0.0, u_gradDelta.z);
    return vec3(volumeValue(x + dx) - volumeValue(x - dx),
                volumeValue(x + dy) - volumeValue(x - dy),
                volumeValue(x + dz) - volumeValue(x - dz)) * u_gradScale;
}
#endif

#ifndef HAVE_SAMPLE_VALUE_GRADIENT
float sampleValueGradient(vec3 y, out vec3 x, out float inside, out vec3 gradient)
{
    float v = sampleValue(y, x, inside);
    gradient = gradientAt(y, x);
    return v;
}
#endif
