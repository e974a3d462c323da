// SPDX-License-Identifier: MIT
#include "render/neighbourtextures.h"

#include "render/glallocationcheck.h"
#include "render/texture3d.h"

#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>
#include <numeric>
#include <vector>

namespace palpate {

namespace {

// The same texel values VolumeTexture uploads: signed integers shifted to unsigned, 32-bit types as float.
template<typename T> auto storageValue(T v)
{
    if constexpr (std::is_same_v<T, std::uint8_t> || std::is_same_v<T, std::uint16_t>)
        return v;
    else if constexpr (std::is_same_v<T, std::int8_t>)
        return std::uint8_t(int(v) + 128);
    else if constexpr (std::is_same_v<T, std::int16_t>)
        return std::uint16_t(int(v) + 32768);
    else
        return float(v);
}

std::size_t storageSize(VoxelType t)
{
    switch (t) {
    case VoxelType::UInt8:
    case VoxelType::Int8:
        return 1;
    case VoxelType::UInt16:
    case VoxelType::Int16:
        return 2;
    default:
        return 4;
    }
}

} // namespace

std::int64_t NeighbourTextures::bytesNeeded(const Volume &v)
{
    return v.voxelCount() * 8 * std::int64_t(storageSize(v.voxelType()));
}

bool NeighbourTextures::upload(GlFunctions &gl, const Volume &v, std::int64_t budgetBytes)
{
    release(gl);
    if (bytesNeeded(v) > budgetBytes)
        return false;
    const glm::ivec3 n = v.dims();
    clearGlErrors(gl);
    bool ok = true;
    dispatchVoxelType(v.voxelType(), [&](auto tag) {
        using T = decltype(tag);
        using S = decltype(storageValue(T {}));
        const T *d = v.dataAs<T>();
        const std::size_t sliceLen = std::size_t(n.x) * std::size_t(n.y);
        // Slabs of z keep the temporary buffers small; each slab is filled in parallel over its slices.
        const int slab = std::max(1, int((std::size_t(32) << 20) / (sliceLen * 4 * sizeof(S))));
        std::vector<S> plus, minus;
        const GLenum type = sizeof(S) == 1 ? GL_UNSIGNED_BYTE : (sizeof(S) == 2 ? GL_UNSIGNED_SHORT : GL_FLOAT);
        const GLint internal = sizeof(S) == 1 ? GL_RGBA8 : (sizeof(S) == 2 ? GL_RGBA16 : GL_RGBA32F);
        m_plus = createTexture3D(gl, GL_LINEAR);
        gl.glTexImage3D(GL_TEXTURE_3D, 0, internal, n.x, n.y, n.z, 0, GL_RGBA, type, nullptr);
        m_minus = createTexture3D(gl, GL_LINEAR);
        gl.glTexImage3D(GL_TEXTURE_3D, 0, internal, n.x, n.y, n.z, 0, GL_RGBA, type, nullptr);
        gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        for (int z0 = 0; z0 < n.z; z0 += slab) {
            const int depth = std::min(slab, n.z - z0);
            plus.resize(sliceLen * 4 * std::size_t(depth));
            minus.resize(plus.size());
            std::vector<int> zs(static_cast<std::size_t>(depth), 0);
            std::iota(zs.begin(), zs.end(), z0);
            QtConcurrent::blockingMap(zs, [&](int z) {
                const int zm = std::max(z - 1, 0), zp = std::min(z + 1, n.z - 1);
                for (int y = 0; y < n.y; ++y) {
                    const int ym = std::max(y - 1, 0), yp = std::min(y + 1, n.y - 1);
                    const T *row = d + v.linearIndex(0, y, z);
                    const T *rowYm = d + v.linearIndex(0, ym, z), *rowYp = d + v.linearIndex(0, yp, z);
                    const T *rowZm = d + v.linearIndex(0, y, zm), *rowZp = d + v.linearIndex(0, y, zp);
                    S *p = plus.data() + (std::size_t(z - z0) * sliceLen + std::size_t(y) * std::size_t(n.x)) * 4;
                    S *m = minus.data() + (p - plus.data());
                    for (int x = 0; x < n.x; ++x, p += 4, m += 4) {
                        const int xm = std::max(x - 1, 0), xp = std::min(x + 1, n.x - 1);
                        p[0] = storageValue(row[x]);
                        p[1] = storageValue(row[xp]);
                        p[2] = storageValue(rowYp[x]);
                        p[3] = storageValue(rowZp[x]);
                        m[0] = storageValue(row[xm]);
                        m[1] = storageValue(rowYm[x]);
                        m[2] = storageValue(rowZm[x]);
                        m[3] = S(0);
                    }
                }
            });
            gl.glBindTexture(GL_TEXTURE_3D, m_plus);
            gl.glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, z0, n.x, n.y, depth, GL_RGBA, type, plus.data());
            gl.glBindTexture(GL_TEXTURE_3D, m_minus);
            gl.glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, z0, n.x, n.y, depth, GL_RGBA, type, minus.data());
        }
        ok = textureAllocationError(gl).isEmpty();
    });
    gl.glBindTexture(GL_TEXTURE_3D, 0);
    if (!ok) {
        release(gl); // e.g. out of memory: shading falls back to seven fetches, same image
        return false;
    }
    m_source = &v;
    m_revision = v.revision();
    return true;
}

void NeighbourTextures::release(GlFunctions &gl)
{
    if (m_plus)
        gl.glDeleteTextures(1, &m_plus);
    if (m_minus)
        gl.glDeleteTextures(1, &m_minus);
    m_plus = m_minus = 0;
    m_source = nullptr;
}

} // namespace palpate
