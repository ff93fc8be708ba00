vtk_module_add_module(ShadeKit::IOVolume
  CLASSES
    vtkShadeKitVolumeFileReader
    vtkShadeKitVolumeHeader
    vtkShadeKitINRReader)
# INR and .inr.gz: CGAL's ImageIO (with zlib). DICOM: Debian's vtk-dicom (libvtk-dicom-dev), a
# VTK module of its own built against the same VTK. zlib: the gzip headers are read here, to check
# sizes before any reader allocates.
find_package(DICOM 0.8 REQUIRED)
find_package(ZLIB REQUIRED)
vtk_module_link(ShadeKit::IOVolume PRIVATE CGAL::CGAL_ImageIO VTK::DICOM ZLIB::ZLIB)
