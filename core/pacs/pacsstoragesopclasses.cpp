// SPDX-License-Identifier: MIT
#include "dcmtk/config/osconfig.h" // DCMTK requires its configuration first

#include "core/pacs/pacsstoragesopclasses.h"

#include "dcmtk/dcmdata/dcuid.h"

#include <set>
#include <string>

namespace palpate::PacsStorageSopClasses {

const std::vector<const char *> &forGet()
{
    static const std::vector<const char *> classes = {
        UID_CTImageStorage,
        UID_EnhancedCTImageStorage,
        UID_LegacyConvertedEnhancedCTImageStorage,
        UID_MRImageStorage,
        UID_EnhancedMRImageStorage,
        UID_LegacyConvertedEnhancedMRImageStorage,
        UID_EnhancedMRColorImageStorage,
        UID_PositronEmissionTomographyImageStorage,
        UID_EnhancedPETImageStorage,
        UID_LegacyConvertedEnhancedPETImageStorage,
        UID_NuclearMedicineImageStorage,
        UID_RTDoseStorage,
        UID_UltrasoundImageStorage,
        UID_UltrasoundMultiframeImageStorage,
        UID_SecondaryCaptureImageStorage,
        UID_MultiframeGrayscaleByteSecondaryCaptureImageStorage,
        UID_MultiframeGrayscaleWordSecondaryCaptureImageStorage,
        UID_MultiframeTrueColorSecondaryCaptureImageStorage,
        UID_ComputedRadiographyImageStorage,
        UID_DigitalXRayImageStorageForPresentation,
        UID_DigitalXRayImageStorageForProcessing,
        UID_XRayAngiographicImageStorage,
        UID_EnhancedXAImageStorage,
        UID_XRayRadiofluoroscopicImageStorage,
        UID_EnhancedXRFImageStorage,
        UID_XRay3DAngiographicImageStorage,
        UID_XRay3DCraniofacialImageStorage,
        UID_BreastTomosynthesisImageStorage,
        UID_DigitalMammographyXRayImageStorageForPresentation,
        UID_OphthalmicTomographyImageStorage,
        UID_VLPhotographicImageStorage,
    };
    return classes;
}

std::vector<const char *> forMove()
{
    std::vector<const char *> out = forGet();
    std::set<std::string> seen(out.begin(), out.end());
    for (int i = 0; i < numberOfDcmAllStorageSOPClassUIDs && out.size() < 127; ++i) {
        if (seen.insert(dcmAllStorageSOPClassUIDs[i]).second)
            out.push_back(dcmAllStorageSOPClassUIDs[i]);
    }
    return out;
}

QStringList uncompressedTransferSyntaxes()
{
    return { QStringLiteral(UID_LittleEndianExplicitTransferSyntax),
        QStringLiteral(UID_LittleEndianImplicitTransferSyntax), QStringLiteral(UID_BigEndianExplicitTransferSyntax) };
}

QStringList acceptedTransferSyntaxes()
{
    return uncompressedTransferSyntaxes()
        + QStringList { QStringLiteral(UID_DeflatedExplicitVRLittleEndianTransferSyntax),
              QStringLiteral(UID_RLELosslessTransferSyntax), QStringLiteral(UID_JPEGProcess14SV1TransferSyntax),
              QStringLiteral(UID_JPEGProcess14TransferSyntax), QStringLiteral(UID_JPEGProcess1TransferSyntax),
              QStringLiteral(UID_JPEGProcess2_4TransferSyntax), QStringLiteral(UID_JPEGLSLosslessTransferSyntax),
              QStringLiteral(UID_JPEGLSLossyTransferSyntax) };
}

} // namespace palpate::PacsStorageSopClasses
