// SPDX-License-Identifier: MIT
#include "render/resampleddeformation.h"

#include <QElapsedTimer>
#include <QtConcurrent/QtConcurrentRun>

namespace palpate {

bool ResampledDeformation::apply(GlFunctions &gl, const DisplacementField &field, std::uint64_t fieldVersion,
    const CellMarks &unshaded, int iterations)
{
    const ConstVolumePtr &rest = m_volume.sampled();
    if (!rest || !m_volume.id())
        return false;
    m_lastMs = 0.0;
    if (m_pending.isValid() && m_pending.isFinished()) {
        const VolumePtr values = m_pending.result();
        m_pending = {};
        if (values)
            take(values, m_job.box, m_job.changed, m_job.version, m_job.iterations);
        else
            m_failedVersion = m_job.version;
    }
    const bool current = m_values && m_version == fieldVersion && m_iterations >= iterations;
    if (current) {
        if (!m_applied)
            upload(gl);
        return true;
    }
    restore(gl);
    if (fieldVersion == m_failedVersion)
        return false;
    if (m_pending.isValid()) // running: for this field, or the next frame asks again once it is done
        return false;
    QElapsedTimer clock;
    clock.start();
    m_values.reset();
    const glm::ivec3 n = rest->dims();
    const VoxelBox changed = DeformedResample::changedVoxels(unshaded.boxMin, unshaded.boxMax, n);
    const VoxelBox box = DeformedResample::resampleBox(changed, n, m_occupancy.ranges().brickSize);
    if (changed.isEmpty() || box.voxelCount() > maxVoxels) {
        m_failedVersion = fieldVersion;
        return false;
    }
    // The voxels that take the inverse: those of the marked cells (a cell holds about this many voxel centres).
    const glm::dvec3 perCell = field.nodeSpacingMm() / rest->geometry().spacing;
    const double inverted = double(unshaded.marked) * perCell.x * perCell.y * perCell.z;
    if (inverted > double(waitVoxels)) {
        // A copy of the field and of the marks: the worker must not see the next drag step.
        m_job = Job { box, changed, fieldVersion, iterations };
        DisplacementField copy = field;
        copy.inverseStart(); // solved here: the worker runs the resampling alone, without nested parallel loops
        m_pending = QtConcurrent::run([rest, copy = std::move(copy), box, changed, iterations, mask = unshaded.mask] {
            return DeformedResample::resample(*rest, copy, box, changed, iterations, &mask, false);
        });
        m_watcher.setFuture(m_pending);
        return false;
    }
    const VolumePtr values = DeformedResample::resample(*rest, field, box, changed, iterations, &unshaded.mask);
    if (!values) {
        m_failedVersion = fieldVersion;
        return false;
    }
    take(values, box, changed, fieldVersion, iterations);
    upload(gl);
    m_lastMs = double(clock.nsecsElapsed()) * 1e-6;
    return true;
}

void ResampledDeformation::take(
    VolumePtr values, const VoxelBox &box, const VoxelBox &changed, std::uint64_t version, int iterations)
{
    m_values = std::move(values);
    m_box = box;
    m_changed = changed;
    m_version = version;
    m_iterations = iterations;
}

void ResampledDeformation::upload(GlFunctions &gl)
{
    m_volume.uploadRegion(gl, *m_values, VoxelBox { glm::ivec3(0), m_box.dims() - 1 }, m_box.lo);
    m_occupancy.setResampled(m_values.get(), m_box);
    m_applied = true;
    m_neighboursPatched = false;
    neighboursUploaded(gl);
}

void ResampledDeformation::neighboursUploaded(GlFunctions &gl)
{
    m_neighboursPatched = false;
    if (!m_applied || !m_neighbours.valid())
        return;
    // A voxel's neighbour texels change where it or a neighbour lies in the changed region; the box holds that
    // region grown by two, all that those texels read.
    m_neighbours.uploadRegion(gl, *m_values, m_box.lo, m_changed.grown(1, m_volume.sampled()->dims()));
    m_neighboursPatched = true;
}

void ResampledDeformation::restore(GlFunctions &gl)
{
    if (!m_applied)
        return;
    const ConstVolumePtr &rest = m_volume.sampled();
    m_volume.uploadRegion(gl, *rest, m_box, m_box.lo);
    m_occupancy.setResampled(nullptr, VoxelBox {});
    if (m_neighboursPatched && m_neighbours.valid())
        m_neighbours.uploadRegion(gl, *rest, glm::ivec3(0), m_changed.grown(1, rest->dims()));
    m_applied = false;
    m_neighboursPatched = false;
}

void ResampledDeformation::forget()
{
    m_pending.waitForFinished(); // it read the volume that is going away
    m_pending = {};
    m_values.reset();
    m_applied = false;
    m_neighboursPatched = false;
    m_failedVersion = ~std::uint64_t(0);
}

} // namespace palpate
