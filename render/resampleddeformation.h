// SPDX-License-Identifier: MIT
#pragma once

#include "core/raycast/deformedresample.h"
#include "core/raycast/deformedsampling.h"
#include "render/neighbourtextures.h"
#include "render/occupancytexture.h"
#include "render/volumetexture.h"

#include <QFuture>
#include <QFutureWatcher>

#include <cstdint>

namespace palpate {

// Frames of a deformation that holds still drawn as undeformed frames: the deformed region is resampled once
// (DeformedResample) into the volume texture itself, and into the neighbour textures and the occupancy's ranges,
// so each sample reads the volume once, as without a deformation, instead of taking the inverse. Restored from the
// volume when the field changes or a frame needs the inverse again; the last resampling is kept, so going back to
// it is an upload only.
class ResampledDeformation
{
public:
    // A deformation whose region holds more voxels than this (128 MiB of 16-bit voxels) is drawn with the inverse.
    static constexpr std::int64_t maxVoxels = std::int64_t(64) << 20;
    // Up to about this many voxels to take the inverse at (some 50-100 ms on two cores), the frame that asks waits for
    // the resampling; a larger one runs on a worker thread while frames take the inverse, and ready() says when the
    // next frame can use it.
    static constexpr std::int64_t waitVoxels = std::int64_t(2) << 20;

    ResampledDeformation(VolumeTexture &volume, OccupancyTexture &occupancy, NeighbourTextures &neighbours)
        : m_volume(volume), m_occupancy(occupancy), m_neighbours(neighbours)
    {
    }
    ~ResampledDeformation() { m_pending.waitForFinished(); }
    // Emits finished() when a resampling on the worker thread is done.
    QFutureWatcher<VolumePtr> &ready() { return m_watcher; }

    // Makes the textures hold V' of `field` (fieldVersion: DisplacementTexture::version) with at least
    // `iterations` of the inverse; false when that cannot be (then they hold the volume: draw with the inverse).
    bool apply(GlFunctions &gl, const DisplacementField &field, std::uint64_t fieldVersion, const CellMarks &unshaded,
        int iterations);
    // Back to the volume's own voxels, if they hold a resampling.
    void restore(GlFunctions &gl);
    // The neighbour textures were made anew (from the volume): resample them too while applied.
    void neighboursUploaded(GlFunctions &gl);
    // The textures were made anew from another volume: nothing is applied, nothing kept.
    void forget();

    bool applied() const { return m_applied; }
    const VoxelBox &box() const { return m_box; }
    double lastResampleMs() const { return m_lastMs; }

private:
    void upload(GlFunctions &gl);
    void take(VolumePtr values, const VoxelBox &box, const VoxelBox &changed, std::uint64_t version, int iterations);

    struct Job // what a resampling was asked for
    {
        VoxelBox box;
        VoxelBox changed;
        std::uint64_t version = 0;
        int iterations = 0;
    };
    QFuture<VolumePtr> m_pending;
    QFutureWatcher<VolumePtr> m_watcher;
    Job m_job;

    VolumeTexture &m_volume;
    OccupancyTexture &m_occupancy;
    NeighbourTextures &m_neighbours;
    VolumePtr m_values; // V' over m_box, for m_version with m_iterations
    VoxelBox m_box;
    VoxelBox m_changed;
    std::uint64_t m_version = 0;
    int m_iterations = 0;
    std::uint64_t m_failedVersion = ~std::uint64_t(0); // the field version that could not be resampled
    bool m_applied = false;
    bool m_neighboursPatched = false;
    double m_lastMs = 0.0;
};

} // namespace palpate
