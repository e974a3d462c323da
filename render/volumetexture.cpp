// SPDX-License-Identifier: MIT
#include "render/volumetexture.h"

#include "render/glallocationcheck.h"
#include "render/texelstorage.h"
#include "render/texture3d.h"
#include "render/volumedownsampler.h"

#include <QLoggingCategory>

#include <vector>

Q_LOGGING_CATEGORY(lcVolumeTexture, "palpate.render.volumetexture")

namespace palpate {

namespace {

struct TexFormat
{
    GLint internal;
    GLenum type;
    std::size_t bytes;
    float scale;
    float offset;
};

TexFormat formatFor(VoxelType t)
{
    switch (t) {
    case VoxelType::UInt8:
        return { GL_R8, GL_UNSIGNED_BYTE, 1, 255.0f, 0.0f };
    case VoxelType::Int8:
        return { GL_R8, GL_UNSIGNED_BYTE, 1, 255.0f, -128.0f };
    case VoxelType::UInt16:
        return { GL_R16, GL_UNSIGNED_SHORT, 2, 65535.0f, 0.0f };
    case VoxelType::Int16:
        return { GL_R16, GL_UNSIGNED_SHORT, 2, 65535.0f, -32768.0f };
    case VoxelType::UInt32:
    case VoxelType::Int32:
    case VoxelType::Float32:
        break;
    }
    return { GL_R32F, GL_FLOAT, 4, 1.0f, 0.0f };
}

// One z-slab converted to the texture's storage type (storageValue).
template<typename T> void convertSlab(const T *src, std::size_t count, std::vector<std::byte> &dst)
{
    using S = decltype(storageValue(T {}));
    dst.resize(count * sizeof(S));
    auto *d = reinterpret_cast<S *>(dst.data());
    for (std::size_t i = 0; i < count; ++i)
        d[i] = storageValue(src[i]);
}

} // namespace

bool VolumeTexture::upload(GlFunctions &gl, const ConstVolumePtr &volume, std::int64_t budgetBytes, QString *error)
{
    release(gl);
    m_source = volume;
    m_sampled.reset();
    m_notice.clear();
    if (!volume)
        return true;
    const TexFormat fmt = formatFor(volume->voxelType());
    GLint maxDim = 256;
    gl.glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maxDim);
    const DownsampleResult ds = downsampleToFit(volume, maxDim, budgetBytes, fmt.bytes);
    m_sampled = ds.volume;
    m_notice = ds.notice;
    m_revision = volume->revision();
    m_scale = fmt.scale;
    m_offset = fmt.offset;
    if (!m_notice.isEmpty())
        qCInfo(lcVolumeTexture) << m_notice;

    const glm::ivec3 n = m_sampled->dims();
    clearGlErrors(gl);
    m_id = createTexture3D(gl, GL_LINEAR);
    gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const VoxelType vt = m_sampled->voxelType();
    const bool direct = vt == VoxelType::UInt8 || vt == VoxelType::UInt16 || vt == VoxelType::Float32;
    gl.glTexImage3D(
        GL_TEXTURE_3D, 0, fmt.internal, n.x, n.y, n.z, 0, GL_RED, fmt.type, direct ? m_sampled->data() : nullptr);
    if (!direct) {
        // Converted slab by slab so a large volume never needs a second full copy in memory.
        const std::size_t slice = std::size_t(n.x) * std::size_t(n.y);
        const int slab = std::max(1, int((std::size_t(16) << 20) / std::max<std::size_t>(1, slice * fmt.bytes)));
        std::vector<std::byte> buf;
        for (int z = 0; z < n.z; z += slab) {
            const int depth = std::min(slab, n.z - z);
            dispatchVoxelType(vt, [&](auto tag) {
                using T = decltype(tag);
                convertSlab(m_sampled->dataAs<T>() + std::size_t(z) * slice, slice * std::size_t(depth), buf);
            });
            gl.glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, z, n.x, n.y, depth, GL_RED, fmt.type, buf.data());
        }
    }
    const QString failure = textureAllocationError(gl);
    gl.glBindTexture(GL_TEXTURE_3D, 0);
    if (!failure.isEmpty()) {
        if (error)
            *error = QStringLiteral("could not upload a %1×%2×%3 volume texture (%4)")
                         .arg(n.x)
                         .arg(n.y)
                         .arg(n.z)
                         .arg(failure);
        release(gl);
        return false;
    }
    return true;
}

void VolumeTexture::uploadRegion(GlFunctions &gl, const Volume &values, const VoxelBox &box, const glm::ivec3 &at)
{
    if (!m_id || box.isEmpty())
        return;
    const glm::ivec3 d = box.dims();
    gl.glBindTexture(GL_TEXTURE_3D, m_id);
    gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    dispatchVoxelType(values.voxelType(), [&](auto tag) {
        using T = decltype(tag);
        using S = decltype(storageValue(T {}));
        const GLenum type = sizeof(S) == 1 ? GL_UNSIGNED_BYTE : (sizeof(S) == 2 ? GL_UNSIGNED_SHORT : GL_FLOAT);
        const T *src = values.dataAs<T>();
        const std::size_t slice = std::size_t(d.x) * std::size_t(d.y);
        const int slab = std::max(1, int((std::size_t(16) << 20) / std::max<std::size_t>(1, slice * sizeof(S))));
        std::vector<S> buf;
        for (int z0 = 0; z0 < d.z; z0 += slab) {
            const int depth = std::min(slab, d.z - z0);
            buf.resize(slice * std::size_t(depth));
            S *out = buf.data();
            for (int z = z0; z < z0 + depth; ++z)
                for (int y = 0; y < d.y; ++y) {
                    const T *row = src + values.linearIndex(box.lo.x, box.lo.y + y, box.lo.z + z);
                    for (int x = 0; x < d.x; ++x)
                        *out++ = storageValue(row[x]);
                }
            gl.glTexSubImage3D(GL_TEXTURE_3D, 0, at.x, at.y, at.z + z0, d.x, d.y, depth, GL_RED, type, buf.data());
        }
    });
    gl.glBindTexture(GL_TEXTURE_3D, 0);
}

void VolumeTexture::release(GlFunctions &gl)
{
    if (m_id)
        gl.glDeleteTextures(1, &m_id);
    m_id = 0;
}

} // namespace palpate
