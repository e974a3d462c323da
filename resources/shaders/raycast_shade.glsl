// SPDX-License-Identifier: MIT
// Extension point "shade": two-sided Blinn-Phong with a headlight (light = view direction, so H = L).

vec3 shade(vec3 rgb, vec3 gradient)
{
    vec3 n = gradient * inversesqrt(max(dot(gradient, gradient), 1e-14));
    float ndl = abs(dot(n, u_lightDir));
    return min(rgb * (u_material.x + u_material.y * ndl) + vec3(u_material.z * pow(ndl, u_material.w)), vec3(1.0));
}
