# An independent reader for what the plugin writes: ITK's NRRD and
# MetaImage code, the one 3D Slicer uses (Debian: libinsighttoolkit5-dev).
# Without ITK the orientation test is not registered, and says so.
find_package(ITK QUIET COMPONENTS ITKCommon ITKIOImageBase ITKIONRRD ITKIOMeta)
if (NOT ITK_FOUND)
  message(STATUS "ITK not found: pv.Orientation (label maps placed as ITK reads their source) is not registered")
  return ()
endif ()
add_executable(gve-itk-alignment gve_itk_alignment.cxx)
target_link_libraries(gve-itk-alignment PRIVATE ${ITK_LIBRARIES})
target_include_directories(gve-itk-alignment PRIVATE ${ITK_INCLUDE_DIRS})
set(GVE_ITK_ALIGNMENT "$<TARGET_FILE:gve-itk-alignment>" PARENT_SCOPE)
