# Every format on files the tests write (NIfTI headers written byte by byte with known sform and
# qform matrices, MetaImage headers with a TransformMatrix, VTK's NIfTI, XML and DICOM writers),
# the real volumes of libcgal-demo, insighttoolkit5-examples and mricron-data, pydicom's test
# files, and bad input made by corrupting or cutting valid files.
shadekit_add_gtest(ShadeKitIOVolumeTests
  SOURCES TestVolumeFileReader.cxx
  LIBRARIES ShadeKit::IOVolume VTK::IOImage VTK::IOXML VTK::CommonDataModel VTK::CommonMath)
find_package(DICOM 0.8 REQUIRED)
find_package(ZLIB REQUIRED)
target_link_libraries(ShadeKitIOVolumeTests PRIVATE VTK::DICOM ZLIB::ZLIB)
target_compile_definitions(ShadeKitIOVolumeTests PRIVATE
  SHADEKIT_EXTERNAL_DATA_DIR="${SHADEKIT_EXTERNAL_DATA_DIR}"
  SHADEKIT_PYDICOM_DIR="/usr/lib/python3/dist-packages/pydicom/data/test_files")
