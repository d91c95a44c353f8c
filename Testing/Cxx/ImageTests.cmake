# Regression images of the lecture's scenes against Data/Baseline, compared with
# vtkImageDifference: no pixel may differ by more than 2 grey levels (the function's default).
# Regenerate: SCANSHADE_REGENERATE_BASELINES=1 ctest -L baseline
set(baseline "${PROJECT_SOURCE_DIR}/Data/Baseline")
set(view --size 256x256 --camera-position 1.2,-2.2,1.0 --focal-point 0,0,0 --view-up 0,0,1)
set(key_light --light -1.5,-2,3)

foreach(mode IN ITEMS flat gouraud phong)
  # The smooth sphere, and the low-polygon one whose Gouraud image shows Mach bands.
  scanshade_add_image_test(NAME Image.SphereSmooth-${mode}
    ARGS --source sphere --resolution 64 --mode ${mode} ${view} ${key_light}
    BASELINE "${baseline}/SphereSmooth-${mode}.png")
  scanshade_add_image_test(NAME Image.SphereLowPoly-${mode}
    ARGS --source sphere --resolution 10 --mode ${mode} ${view} ${key_light}
    BASELINE "${baseline}/SphereLowPoly-${mode}.png")
endforeach()

scanshade_add_image_test(NAME Image.SphereTwoLights-phong
  ARGS --source sphere --resolution 64 --mode phong ${view} ${key_light} --light 2.5,-0.5,-1,0.6
  BASELINE "${baseline}/SphereTwoLights-phong.png")
scanshade_add_image_test(NAME Image.SphereTwoLights-gouraud
  ARGS --source sphere --resolution 16 --mode gouraud ${view} ${key_light} --light 2.5,-0.5,-1,0.6
  BASELINE "${baseline}/SphereTwoLights-gouraud.png")
scanshade_add_image_test(NAME Image.AttenuationLecture
  ARGS --source sphere --resolution 64 --mode phong ${view} --light 0.3,-0.9,0.7,1.5
    --attenuation lecture --attenuation-k 0.5
  BASELINE "${baseline}/AttenuationLecture.png")
scanshade_add_image_test(NAME Image.AttenuationInverseSquare
  ARGS --source sphere --resolution 64 --mode phong ${view} --light 0.3,-0.9,0.7,1.5
    --attenuation inverse-square
  BASELINE "${baseline}/AttenuationInverseSquare.png")
scanshade_add_image_test(NAME Image.SphereLowPoly-phong-screen
  ARGS --source sphere --resolution 10 --mode phong --interpolation screen ${view} ${key_light}
  BASELINE "${baseline}/SphereLowPoly-phong-screen.png")
scanshade_add_image_test(NAME Image.Torus-phong
  ARGS --source torus --resolution 48 --mode phong --size 320x240 --camera-position 0,-3.5,3
    --view-up 0,0,1 --light -2,-2,4
  BASELINE "${baseline}/Torus-phong.png")
scanshade_add_image_test(NAME Image.Cube-flat
  ARGS --source cube --mode flat --size 200x200 --camera-position 2,1.5,2.5 --light 3,4,5
  BASELINE "${baseline}/Cube-flat.png")
# Averaged normals from vtkBoundaryAwareNormals: the cube's 8 shared corners split per face at
# the 30-degree feature angle, so Gouraud keeps the faces flat-looking and the edges sharp.
scanshade_add_image_test(NAME Image.CubeAveragedNormals-gouraud
  ARGS --source cube --mode gouraud --normals averaged --size 200x200 --camera-position 2,1.5,2.5
    --light 3,4,5
  BASELINE "${baseline}/CubeAveragedNormals-gouraud.png")

# A bumpy sphere (Data/BumpMaps/dimples.png through VTK's textured sphere): the height image
# per facet in flat shading, per vertex in Gouraud and Phong shading, per pixel in Phong.
set(bumps --source sphere --resolution 48 --bump-map "${PROJECT_SOURCE_DIR}/Data/BumpMaps/dimples.png"
  --bump-scale 0.0002 ${view} ${key_light})
scanshade_add_image_test(NAME Image.BumpySphere-flat-per-facet
  ARGS ${bumps} --mode flat
  BASELINE "${baseline}/BumpySphere-flat-per-facet.png")
foreach(mode IN ITEMS gouraud phong)
  scanshade_add_image_test(NAME Image.BumpySphere-${mode}-per-vertex
    ARGS ${bumps} --mode ${mode} --bump-per-vertex
    BASELINE "${baseline}/BumpySphere-${mode}-per-vertex.png")
endforeach()
scanshade_add_image_test(NAME Image.BumpySphere-phong-per-pixel
  ARGS ${bumps} --mode phong
  BASELINE "${baseline}/BumpySphere-phong-per-pixel.png")
# The same textured sphere with a bump scale of 0: the smooth reference for the README's pictures.
scanshade_add_image_test(NAME Image.BumpySphere-phong-scale0
  ARGS ${bumps} --mode phong --bump-scale 0
  BASELINE "${baseline}/BumpySphere-phong-scale0.png")
