// SPDX-License-Identifier: MIT
#include "render/neighbourtextures.h"

#include "render/glallocationcheck.h"
#include "render/texelstorage.h"
#include "render/texture3d.h"

#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>
#include <numeric>
#include <vector>

namespace palpate {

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
    const std::size_t size = storageSize(v.voxelType());
    const GLenum type = size == 1 ? GL_UNSIGNED_BYTE : (size == 2 ? GL_UNSIGNED_SHORT : GL_FLOAT);
    const GLint internal = size == 1 ? GL_RGBA8 : (size == 2 ? GL_RGBA16 : GL_RGBA32F);
    m_plus = createTexture3D(gl, GL_LINEAR);
    gl.glTexImage3D(GL_TEXTURE_3D, 0, internal, n.x, n.y, n.z, 0, GL_RGBA, type, nullptr);
    m_minus = createTexture3D(gl, GL_LINEAR);
    gl.glTexImage3D(GL_TEXTURE_3D, 0, internal, n.x, n.y, n.z, 0, GL_RGBA, type, nullptr);
    m_dims = n;
    writeRegion(gl, v, glm::ivec3(0), VoxelBox { glm::ivec3(0), n - 1 });
    const bool ok = textureAllocationError(gl).isEmpty();
    gl.glBindTexture(GL_TEXTURE_3D, 0);
    if (!ok) {
        release(gl); // e.g. out of memory: shading falls back to seven fetches, same image
        return false;
    }
    m_source = &v;
    m_revision = v.revision();
    return true;
}

void NeighbourTextures::uploadRegion(
    GlFunctions &gl, const Volume &values, const glm::ivec3 &valuesAt, const VoxelBox &region)
{
    if (!valid() || region.isEmpty())
        return;
    writeRegion(gl, values, valuesAt, region);
    gl.glBindTexture(GL_TEXTURE_3D, 0);
}

void NeighbourTextures::writeRegion(
    GlFunctions &gl, const Volume &values, const glm::ivec3 &valuesAt, const VoxelBox &region)
{
    const glm::ivec3 n = m_dims;
    const glm::ivec3 r = region.dims();
    dispatchVoxelType(values.voxelType(), [&](auto tag) {
        using T = decltype(tag);
        using S = decltype(storageValue(T {}));
        const T *d = values.dataAs<T>();
        // A voxel's neighbours clamp to the volume's border (as the texture's own filtering does), then are read
        // from `values`, whose voxel 0 sits at valuesAt.
        auto at = [&](int x, int y, int z) {
            return storageValue(d[values.linearIndex(x - valuesAt.x, y - valuesAt.y, z - valuesAt.z)]);
        };
        const std::size_t rowLen = std::size_t(r.x);
        const std::size_t sliceLen = rowLen * std::size_t(r.y);
        // Slabs of z keep the temporary buffers small; each slab is filled in parallel over its slices.
        const int slab = std::max(1, int((std::size_t(32) << 20) / (sliceLen * 4 * sizeof(S))));
        std::vector<S> plus, minus;
        const GLenum type = sizeof(S) == 1 ? GL_UNSIGNED_BYTE : (sizeof(S) == 2 ? GL_UNSIGNED_SHORT : GL_FLOAT);
        gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        for (int z0 = region.lo.z; z0 <= region.hi.z; z0 += slab) {
            const int depth = std::min(slab, region.hi.z + 1 - z0);
            plus.resize(sliceLen * 4 * std::size_t(depth));
            minus.resize(plus.size());
            std::vector<int> zs(static_cast<std::size_t>(depth), 0);
            std::iota(zs.begin(), zs.end(), z0);
            QtConcurrent::blockingMap(zs, [&](int z) {
                const int zm = std::max(z - 1, 0), zp = std::min(z + 1, n.z - 1);
                for (int y = region.lo.y; y <= region.hi.y; ++y) {
                    const int ym = std::max(y - 1, 0), yp = std::min(y + 1, n.y - 1);
                    S *p = plus.data() + (std::size_t(z - z0) * sliceLen + std::size_t(y - region.lo.y) * rowLen) * 4;
                    S *m = minus.data() + (p - plus.data());
                    for (int x = region.lo.x; x <= region.hi.x; ++x, p += 4, m += 4) {
                        const int xm = std::max(x - 1, 0), xp = std::min(x + 1, n.x - 1);
                        p[0] = at(x, y, z);
                        p[1] = at(xp, y, z);
                        p[2] = at(x, yp, z);
                        p[3] = at(x, y, zp);
                        m[0] = at(xm, y, z);
                        m[1] = at(x, ym, z);
                        m[2] = at(x, y, zm);
                        m[3] = S(0);
                    }
                }
            });
            gl.glBindTexture(GL_TEXTURE_3D, m_plus);
            gl.glTexSubImage3D(
                GL_TEXTURE_3D, 0, region.lo.x, region.lo.y, z0, r.x, r.y, depth, GL_RGBA, type, plus.data());
            gl.glBindTexture(GL_TEXTURE_3D, m_minus);
            gl.glTexSubImage3D(
                GL_TEXTURE_3D, 0, region.lo.x, region.lo.y, z0, r.x, r.y, depth, GL_RGBA, type, minus.data());
        }
    });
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
