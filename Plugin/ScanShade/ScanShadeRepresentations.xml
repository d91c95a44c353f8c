<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <RepresentationProxy name="ScanlineSurfaceRepresentation"
                         class="vtkScanlineSurfaceRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="SurfaceRepresentation">
      <Documentation>
        The surface shaded on the CPU with the lecture's flat, Gouraud or Phong shading
        (ScanShade's scanline renderer), with the view's camera and lights and the Ambient,
        Diffuse, Specular and Specular Power of the Lighting properties; drawn into the view with
        its depth, so it composites with the other representations. Monochrome: colours are
        reduced to luminance and scalar colouring is not shown.
      </Documentation>
      <IntVectorProperty name="ScanlineShadingMode" label="Shading" command="SetShadingMode"
                         number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Flat"/>
          <Entry value="1" text="Gouraud"/>
          <Entry value="2" text="Phong"/>
        </EnumerationDomain>
        <Documentation>
          Flat: one intensity per facet. Gouraud (the lecture's, not VTK's per-pixel one):
          intensities at the vertices interpolated across each triangle, so Mach bands show on
          coarse meshes. Phong: normals interpolated and lit at every pixel. Replaces the
          Interpolation property for this representation.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ScanlinePerspectiveCorrect" label="Perspective-Correct Interpolation"
                         command="SetPerspectiveCorrect" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Interpolate intensities and normals perspective-correctly (on) or linearly in screen
          space, the lecture's shortcut (off).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ScanlineNormalsSource" label="Vertex Normals"
                         command="SetNormalsSource" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Input (averaged where missing)"/>
          <Entry value="1" text="Averaged"/>
          <Entry value="2" text="Face"/>
        </EnumerationDomain>
        <Documentation>
          Where Gouraud and Phong take vertex normals from: the data's point normals (averaged
          per surface where there are none), always averaged, or each facet's own normal.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ScanlineAttenuationMode" label="Attenuation"
                         command="SetAttenuationMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="From lights"/>
          <Entry value="1" text="None"/>
          <Entry value="2" text="Lecture 1/(K+d)"/>
          <Entry value="3" text="Inverse square 1/d^2"/>
        </EnumerationDomain>
        <Documentation>
          How positional lights of the view (Light Inspector) attenuate with distance d: their
          own attenuation values, none, the lecture's 1/(K+d), or 1/d^2. The light kit and the
          headlight are directional and never attenuate.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ScanlineAttenuationK" label="Attenuation K"
                            command="SetAttenuationK" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The lecture's constant K in 1/(K+d).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ScanlineClampIntensity" label="Clamp Intensity"
                         command="SetClampIntensity" number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Clamp the intensity to [0, 1] before display.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ScanlineNumberOfThreads" label="Threads"
                         command="SetNumberOfThreads" number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>CPU threads for shading; 0 uses VTK's default. Bit-identical for any value.</Documentation>
      </IntVectorProperty>
    </RepresentationProxy>

    <Extension name="GeometryRepresentation">
      <Documentation>
        Adds "Scanline Surface" (ScanShade's CPU flat, Gouraud and Phong shading) to the
        representation types of GeometryRepresentation.
      </Documentation>
      <RepresentationType subproxy="ScanlineSurfaceRepresentation" text="Scanline Surface"/>
      <SubProxy>
        <Proxy name="ScanlineSurfaceRepresentation" proxygroup="representations"
               proxyname="ScanlineSurfaceRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
          <Exception name="Representation"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Scanline Surface">
            <Property name="ScanlineShadingMode"/>
            <Property name="ScanlinePerspectiveCorrect"/>
            <Property name="ScanlineNormalsSource"/>
            <Property name="ScanlineAttenuationMode"/>
            <Property name="ScanlineAttenuationK"/>
            <Property name="ScanlineClampIntensity"/>
            <Property name="ScanlineNumberOfThreads"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Scanline Surface"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>

    <Extension name="UnstructuredGridRepresentation">
      <Documentation>
        Adds "Scanline Surface" (ScanShade's CPU flat, Gouraud and Phong shading) to the
        representation types of UnstructuredGridRepresentation.
      </Documentation>
      <RepresentationType subproxy="ScanlineSurfaceRepresentation" text="Scanline Surface"/>
      <SubProxy>
        <Proxy name="ScanlineSurfaceRepresentation" proxygroup="representations"
               proxyname="ScanlineSurfaceRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
          <Exception name="Representation"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Scanline Surface">
            <Property name="ScanlineShadingMode"/>
            <Property name="ScanlinePerspectiveCorrect"/>
            <Property name="ScanlineNormalsSource"/>
            <Property name="ScanlineAttenuationMode"/>
            <Property name="ScanlineAttenuationK"/>
            <Property name="ScanlineClampIntensity"/>
            <Property name="ScanlineNumberOfThreads"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Scanline Surface"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>

    <Extension name="StructuredGridRepresentation">
      <Documentation>
        Adds "Scanline Surface" (ScanShade's CPU flat, Gouraud and Phong shading) to the
        representation types of StructuredGridRepresentation.
      </Documentation>
      <RepresentationType subproxy="ScanlineSurfaceRepresentation" text="Scanline Surface"/>
      <SubProxy>
        <Proxy name="ScanlineSurfaceRepresentation" proxygroup="representations"
               proxyname="ScanlineSurfaceRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
          <Exception name="Representation"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Scanline Surface">
            <Property name="ScanlineShadingMode"/>
            <Property name="ScanlinePerspectiveCorrect"/>
            <Property name="ScanlineNormalsSource"/>
            <Property name="ScanlineAttenuationMode"/>
            <Property name="ScanlineAttenuationK"/>
            <Property name="ScanlineClampIntensity"/>
            <Property name="ScanlineNumberOfThreads"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Scanline Surface"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>

    <Extension name="UniformGridRepresentation">
      <Documentation>
        Adds "Scanline Surface" (ScanShade's CPU flat, Gouraud and Phong shading) to the
        representation types of UniformGridRepresentation.
      </Documentation>
      <RepresentationType subproxy="ScanlineSurfaceRepresentation" text="Scanline Surface"/>
      <SubProxy>
        <Proxy name="ScanlineSurfaceRepresentation" proxygroup="representations"
               proxyname="ScanlineSurfaceRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
          <Exception name="Representation"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Scanline Surface">
            <Property name="ScanlineShadingMode"/>
            <Property name="ScanlinePerspectiveCorrect"/>
            <Property name="ScanlineNormalsSource"/>
            <Property name="ScanlineAttenuationMode"/>
            <Property name="ScanlineAttenuationK"/>
            <Property name="ScanlineClampIntensity"/>
            <Property name="ScanlineNumberOfThreads"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Scanline Surface"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
