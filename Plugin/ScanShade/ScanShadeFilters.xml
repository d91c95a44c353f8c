<ServerManagerConfiguration>
  <ProxyGroup name="filters">

    <!-- ================================================================== -->
    <SourceProxy name="ScanShadeBoundaryAwareNormals"
                 class="vtkPVBoundaryAwareNormals"
                 label="Boundary-Aware Normals">
      <Documentation
        long_help="Averaged vertex normals that keep surface discontinuities (region labels, feature edges, boundaries)."
        short_help="Vertex normals per surface.">
        Computes one normal per vertex and per surface meeting at the vertex: the (weighted)
        average of the facet normals of the faces around the vertex that belong to the same
        surface. A vertex where several surfaces meet is duplicated once per surface, so each
        keeps its own normal. Two faces belong to different surfaces when their region labels
        differ, when the angle between their normals exceeds the feature angle (Splitting on),
        or when the edge between them is a mesh boundary or non-manifold. The output has a point
        array "Normals" (unit length); every other point array is copied to the duplicated points.
        Polygons keep their order; triangle strips become triangles.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="cell" number_of_components="1" optional="1"/>
        <Documentation>
          The polygonal data set (or a multiblock of them) to compute normals for. Apply
          Extract Surface first to other data sets.
        </Documentation>
      </InputProperty>
      <DoubleVectorProperty name="FeatureAngle" label="Feature Angle" command="SetFeatureAngle"
                            number_of_elements="1" default_values="30">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>
          Angle in degrees between two adjacent facet normals above which the faces belong to
          different surfaces (when Splitting is on). The lecture's smooth surfaces need a value
          above the angle between neighbouring facets; a box needs one below 90.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Splitting" command="SetSplitting" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Use the feature angle to separate surfaces. Off: only region labels, boundaries and
          non-manifold edges separate them.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Weighting" command="SetWeighting" number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Unweighted"/>
          <Entry value="1" text="Area"/>
          <Entry value="2" text="Angle"/>
        </EnumerationDomain>
        <Documentation>
          How facet normals are weighted in a vertex's average: Unweighted is the lecture's plain
          average of unit facet normals; Area weights by face area; Angle (the default, the most
          accurate measured) weights by the face's corner angle at the vertex, which does not
          depend on how the surface is tessellated.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="RegionArray" label="Region Labels" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2" default_values="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array"
                         none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          An integer cell array of surface labels: faces with different labels never share a
          normal. "None" (the default) uses no labels.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Consistency" command="SetConsistency" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Orient the faces of each connected component consistently, reordering the points of
          reversed polygons. Off: faces whose winding disagrees with a neighbour are treated as
          separated by a non-manifold edge.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AutoOrient" label="Auto Orient" command="SetAutoOrient"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          After Consistency, reverse each connected component whose signed volume is negative,
          so that normals point outwards on closed surfaces (a heuristic on open ones).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeCellNormals" label="Compute Cell Normals"
                         command="SetComputeCellNormals" number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Also output the unit facet normal of each polygon as cell array "Normals".
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GenerateOriginalPointIds" label="Generate Original Point Ids"
                         command="SetGenerateOriginalPointIds" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Output a point array "OriginalPointIds" with the input point id of each output point
          (duplicated points share the id of the point they were split from).
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="ScanShade"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="ScanShadeBumpNormals"
                 class="vtkBumpNormals"
                 label="Bump Normals">
      <Documentation
        long_help="Blinn bump mapping per vertex: point normals perturbed by a height function."
        short_help="Perturb normals by heights.">
        Perturbs the point normals by a height function F (Blinn 1978):
        N' = N + (F_u (N x P_v) - F_v (N x P_u)) / |N|, renormalised, with F = Bump Scale times
        the height. The height is either a height image on the second input (a 2D image, e.g. a
        PNG; RGB is read as luminance), sampled through the input's texture coordinates with
        bilinear central differences, or a point-data scalar array, whose gradient comes from
        each triangle's own geometry. Without input normals they are computed first
        (Boundary-Aware Normals). Output normals "Normals" are unit length; a scale of 0 leaves
        them bit-identical.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1" optional="1"/>
        <Documentation>The surface whose normals are perturbed.</Documentation>
      </InputProperty>
      <InputProperty name="HeightImage" label="Height Image" command="SetInputConnection"
                     port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>An optional 2D height image, sampled through the texture coordinates;
          it takes precedence over Height Array.</Documentation>
      </InputProperty>
      <StringVectorProperty name="HeightArray" label="Height Array" command="SetHeightArrayName"
                            number_of_elements="1" default_values="">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>A point-data scalar array of heights, used when no height image is
          connected.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="BumpScale" label="Bump Scale" command="SetBumpScale"
                            number_of_elements="1" default_values="1">
        <Documentation>Heights are multiplied by this; 0 leaves the normals unchanged.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Wrap" command="SetWrap" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Repeat"/>
          <Entry value="1" text="Clamp"/>
        </EnumerationDomain>
        <Documentation>What the height image holds beyond its border.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="ScanShade"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy name="ScanShadeScanlineShade"
                 class="vtkPScanlineShade"
                 label="Scanline Shade">
      <Documentation
        long_help="Renders polygonal data on the CPU with the lecture's flat, Gouraud or Phong shading into an image."
        short_help="CPU scanline shading into an image.">
        Polygonal data in, a monochrome image out, rendered by a scanline rasterizer with a
        z-buffer: I = Ia*ka + sum_i Ii [kd max(n.s_i, 0) + ks max(v.r_i, 0)^t] att_i. The output
        image has point arrays Intensity (float, clamped to [0,1] unless Clamp Intensity is
        off), Depth (eye-space distance along the view direction, +inf on the background) and
        Mask (1 where a facet covers the pixel centre). Under MPI each rank shades its own piece
        and the images are composited by depth on rank 0, which holds the whole image.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
          <DataType value="vtkCompositeDataSet"/>
        </DataTypeDomain>
        <Documentation>
          The polygonal data set (or a multiblock of them) to shade.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="ImageSize" label="Image Size" command="SetImageSize"
                         number_of_elements="2" default_values="512 512">
        <IntRangeDomain name="range" min="1 1" max="16384 16384"/>
        <Documentation>Width and height of the output image in pixels.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ShadingMode" label="Shading" command="SetShadingMode"
                         number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Flat"/>
          <Entry value="1" text="Gouraud"/>
          <Entry value="2" text="Phong"/>
        </EnumerationDomain>
        <Documentation>
          Flat: one intensity per facet at its centroid with its own normal. Gouraud (the
          lecture's, not VTK's per-pixel one): intensities at the vertices, interpolated across
          the triangle. Phong: normals interpolated, renormalised and lit at every pixel.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PerspectiveCorrect" label="Perspective-Correct Interpolation"
                         command="SetPerspectiveCorrect" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Interpolate shading attributes perspective-correctly (on) or linearly in screen space,
          the lecture's shortcut (off). Depth is always perspective-correct.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NormalsSource" label="Vertex Normals" command="SetNormalsSource"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Input (averaged where missing)"/>
          <Entry value="1" text="Averaged"/>
          <Entry value="2" text="Face"/>
        </EnumerationDomain>
        <Documentation>
          Where Gouraud and Phong take vertex normals from: the input's point normals (averaged
          ones where there are none), always the average over the triangles of the same surface,
          or each triangle's own normal. Flat shading uses facet normals.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Ambient" command="SetAmbient" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The ambient term Ia*ka (added to every covered pixel).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Diffuse" command="SetDiffuse" number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The diffuse coefficient kd (Lambert's term).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Specular" command="SetSpecular" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The specular coefficient ks (Phong's highlight).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SpecularPower" label="Specular Power" command="SetSpecularPower"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="128"/>
        <Documentation>The shininess exponent t of max(v.r, 0)^t.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Lights" command="AddLightSource" clean_command="RemoveAllLights"
                            repeat_command="1" number_of_elements_per_command="5"
                            use_index="0" number_of_elements="5" default_values="0 0 0 1 2">
        <Documentation>
          The lights, one row each: x, y, z, intensity, type. Type 0 is a point light at
          (x, y, z) (it attenuates as Attenuation says); 1 a directional light shining from
          (x, y, z) towards the origin; 2 a headlight at the camera (x, y, z ignored). Several
          lights add up; with no row, a headlight.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AttenuationMode" label="Attenuation" command="SetAttenuationMode"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="From lights (none for these lights)"/>
          <Entry value="1" text="None"/>
          <Entry value="2" text="Lecture 1/(K+d)"/>
          <Entry value="3" text="Inverse square 1/d^2"/>
        </EnumerationDomain>
        <Documentation>
          How point lights attenuate with the distance d to the surface: each light's own
          attenuation values (the lights made here have none), no attenuation, the lecture's
          empirical 1/(K+d), or the physical 1/d^2. Directional lights never attenuate.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AttenuationK" label="Attenuation K" command="SetAttenuationK"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The lecture's constant K in 1/(K+d).</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="UseCustomCamera" label="Custom Camera" command="SetUseCustomCamera"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Off: the camera looks down -z at the whole data set, reset on its bounds as ParaView's
          Reset Camera does (view angle 30). On: the camera below.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CameraPosition" label="Camera Position" command="SetCameraPosition"
                            number_of_elements="3" default_values="0 0 1">
        <Documentation>Where the camera is (vtkCamera's Position).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="UseCustomCamera" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CameraFocalPoint" label="Camera Focal Point"
                            command="SetCameraFocalPoint" number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>The point the camera looks at.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="UseCustomCamera" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CameraViewUp" label="Camera View Up" command="SetCameraViewUp"
                            number_of_elements="3" default_values="0 1 0">
        <Documentation>The direction that is up in the image.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="UseCustomCamera" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CameraViewAngle" label="Camera View Angle"
                            command="SetCameraViewAngle" number_of_elements="1"
                            default_values="30">
        <DoubleRangeDomain name="range" min="0.001" max="179"/>
        <Documentation>Vertical view angle in degrees (perspective projection).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="UseCustomCamera" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="CameraParallelProjection" label="Camera Parallel Projection"
                         command="SetCameraParallelProjection" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Parallel (orthographic) projection instead of perspective.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="UseCustomCamera" value="1"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="CameraParallelScale" label="Camera Parallel Scale"
                            command="SetCameraParallelScale" number_of_elements="1"
                            default_values="1">
        <Documentation>Half the height of the view in world units (parallel projection).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="UseCustomCamera" value="1"/>
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Background" command="SetBackground" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <Documentation>Intensity of pixels no facet covers.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ClampIntensity" label="Clamp Intensity" command="SetClampIntensity"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Clamp Intensity to [0, 1] (off: the model's raw value).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TwoSidedLighting" label="Two-Sided Lighting"
                         command="SetTwoSidedLighting" number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Light facets seen from behind with flipped normals, as VTK's renderer does.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" label="Threads" command="SetNumberOfThreads"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>
          Threads per rank; 0 uses VTK's default. The image is bit-identical for any value.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="ScanShade"/>
      </Hints>
    </SourceProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
