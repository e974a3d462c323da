// SPDX-License-Identifier: MIT
#include "core/deform/tissueclass.h"

namespace palpate {

const char *tissueClassName(TissueClass c)
{
    switch (c) {
    case TissueClass::Void:
        return "void";
    case TissueClass::Soft:
        return "soft";
    case TissueClass::Stiff:
        return "stiff";
    case TissueClass::Bone:
        return "bone";
    }
    return "soft";
}

} // namespace palpate
