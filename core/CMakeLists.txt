# SPDX-License-Identifier: MIT
palpate_glob_sources(core_sources ${CMAKE_CURRENT_SOURCE_DIR})
add_library(palpate_core STATIC ${core_sources})
target_include_directories(palpate_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(palpate_core PUBLIC PALPATE_VERSION="${PROJECT_VERSION}" QT_NO_KEYWORDS)
target_link_libraries(palpate_core
  PUBLIC Qt6::Core Qt6::Concurrent glm::glm
  PRIVATE ZLIB::ZLIB DCMTK::dcmdata DCMTK::dcmimgle DCMTK::dcmimage DCMTK::dcmjpeg DCMTK::dcmjpls DCMTK::dcmnet
          palpate_nifti palpate_teem)
file(GLOB preset_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/presets/*.json)
if(preset_files)
  qt_add_resources(palpate_core "palpate_presets"
    PREFIX "/presets"
    BASE ${PROJECT_SOURCE_DIR}/resources/presets
    FILES ${preset_files})
endif()
palpate_set_warnings(palpate_core)
