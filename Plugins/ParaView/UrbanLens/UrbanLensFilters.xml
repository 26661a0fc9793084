<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- The UrbanLens filters: each takes the buildings of the plugin's readers
     (partitions) or a module reader's polydata. -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="UrbanLensFacades"
                 class="vtkUrbanLensFacadeFilter"
                 label="UrbanLens Facades">
      <Documentation short_help="Footprints and planar façades in footprint order.">
        Per building: the footprint (union of the ground polygons, or the
        walls' bottom edges) and the walls as planar façades in
        counter-clockwise footprint order (vtkFacadeExtractor). Outputs: the
        façade polygons (FacadeId, FacadeIndex, BuildingIndex, SurfaceId),
        the façade table (one row per façade: BuildingId, FacadeIndex, Centre,
        Normal, Width, Height, ...), the footprint rings and the building
        table.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPartitionedDataSetCollection" />
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The buildings of an UrbanLens reader.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="PlanarityTolerance" command="SetPlanarityTolerance"
                            number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0.0001" max="10" />
        <Documentation>Largest distance (m) of a façade vertex from the façade plane.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AngleTolerance" command="SetAngleTolerance"
                            number_of_elements="1" default_values="5">
        <DoubleRangeDomain name="range" min="0.01" max="45" />
        <Documentation>Largest angle (degrees) between the polygon normals of one façade.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FootprintTolerance" command="SetFootprintTolerance"
                            number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Largest distance (m) between a façade's base and the footprint for the façade to count as on the footprint.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumWidth" command="SetMinimumWidth"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Façades narrower than this (m) are left out (0: every wall keeps a façade).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumArea" command="SetMinimumArea"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>Façades with less area (m²) are left out.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Facades" index="0" />
      <OutputPort name="Facade Table" index="1" />
      <OutputPort name="Footprints" index="2" />
      <OutputPort name="Building Table" index="3" />
      <Hints>
        <ShowInMenu category="UrbanLens" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="UrbanLensPanorama"
                 class="vtkUrbanLensPanoramaFilter"
                 label="UrbanLens Panorama">
      <Documentation short_help="The MCOP panorama of one building, with G-buffers.">
        The multi-perspective panorama of one building (Pasewaldt, Trapp and
        Döllner 2013), as `urbanlens panorama -o X.vti` makes it: every
        façade seen by its own orthographic camera, side by side in footprint
        order. An image with the point arrays Color (RGBA) and, with
        G-buffers, WorldPosition, CameraId, Normal and Depth that map every
        pixel back to the building.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPartitionedDataSetCollection" />
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The buildings of an UrbanLens reader.</Documentation>
      </InputProperty>
      <StringVectorProperty name="BuildingId" command="SetBuildingId"
                            number_of_elements="1" default_values="">
        <Documentation>The building (gml:id); empty for the only building of a one-building file.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="MaximumSize" command="SetMaximumSize"
                         number_of_elements="1" default_values="2048">
        <IntRangeDomain name="range" min="16" max="16384" />
        <Documentation>Longest side of the panorama in pixels (the CLI's --max-size).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Layout" command="SetLayout"
                         number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Strip" />
          <Entry value="1" text="Rows" />
        </EnumerationDomain>
        <Documentation>One row of façades, or rows wrapped to the target aspect.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TargetAspect" command="SetTargetAspect"
                            number_of_elements="1" default_values="3">
        <DoubleRangeDomain name="range" min="0.1" max="100" />
        <Documentation>Target width : height of the rows layout.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Generalize" command="SetGeneralizeTolerance"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>Façades within this many metres of one line share a camera (0: one camera per façade).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NearDistance" command="SetNearDistance"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.001" max="100000" />
        <Documentation>Metres kept in front of each façade.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FarDistance" command="SetFarDistance"
                            number_of_elements="1" default_values="-1">
        <DoubleRangeDomain name="range" min="-1" max="100000" />
        <Documentation>Far plane behind each façade in metres; -1: the building's depth + 1.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Style" command="SetStyle"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None" />
          <Entry value="1" text="Edges" />
          <Entry value="2" text="XDoG" />
        </EnumerationDomain>
        <Documentation>The stylization drawn over the panorama (the CLI's --style).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FacadeNumbers" command="SetFacadeNumbers"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Draw the façade numbers in the gaps of the rows layout.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GBuffers" command="SetGBuffers"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Output the float G-buffers (WorldPosition, CameraId, Normal, Depth) besides Color.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="UrbanLens" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="UrbanLensSolarExposure"
                 class="vtkUrbanLensSolarFilter"
                 label="UrbanLens Solar Exposure">
      <Documentation short_help="Annual direct solar irradiation of the façades.">
        Annual direct solar irradiation of every façade (clear sky, NOAA sun
        positions, shadows of the other buildings by ray casting), as
        `urbanlens solar` computes it: one image per façade lying on it, cell
        arrays Irradiation (kWh/m²) and NormalisedIrradiation.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPartitionedDataSetCollection" />
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The buildings of an UrbanLens reader.</Documentation>
      </InputProperty>
      <StringVectorProperty name="BuildingId" command="SetBuildingId"
                            number_of_elements="1" default_values="">
        <Documentation>Only this building's façades (gml:id); empty for every building's.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Resolution" command="SetResolution"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.05" max="100" />
        <Documentation>Raster cell size in metres.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeStepMinutes" command="SetTimeStepMinutes"
                            number_of_elements="1" default_values="60">
        <DoubleRangeDomain name="range" min="1" max="240" />
        <Documentation>Time step of the daily sun positions, minutes.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Year" command="SetYear"
                         number_of_elements="1" default_values="2025">
        <IntRangeDomain name="range" min="1900" max="2100" />
        <Documentation>Year of the sun positions.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Shadows" command="SetShadows"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Cast the shadows of all buildings (off: the CLI's --no-shadows).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="UrbanLens" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="UrbanLensFacadeRasters"
                 class="vtkUrbanLensRasterIndexFilter"
                 label="UrbanLens Facade Rasters">
      <Documentation short_help="Thematic façade rasters of an index.json on the façades.">
        Reads a façade raster index (the index.json that `urbanlens solar -o
        DIR` writes, or one made for any thematic raster) against the input's
        façades: one image per façade with a raster, lying on the façade,
        cell array Value.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPartitionedDataSetCollection" />
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The buildings of an UrbanLens reader, whose façades the index names.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName"
                            number_of_elements="1" default_values="">
        <FileListDomain name="files" />
        <Documentation>The raster index (JSON); the rasters' paths are relative to its folder.</Documentation>
        <Hints>
          <FileChooser extensions="json" file_description="UrbanLens raster index" />
        </Hints>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="UrbanLens" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="UrbanLensStyleWeights"
                 class="vtkUrbanLensStyleWeightsFilter"
                 label="UrbanLens Focus Style Weights">
      <Documentation short_help="Phong, Gooch and line proportions of the city view as point arrays.">
        The city view's style weights (Pan et al. 2013): from the distance to
        the focus buildings or points, the proportions of Phong shading, Gooch shading
        and line drawing, as the point arrays PhongWeight, GoochWeight,
        LineWeight (summing to 1) and StyleWeights, to colour with ParaView's
        own colour maps.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPartitionedDataSetCollection" />
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The buildings of an UrbanLens reader.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FocusBuildings" command="AddFocusBuilding"
                            clean_command="RemoveAllFocusBuildings"
                            repeat_command="1" number_of_elements_per_command="1"
                            number_of_elements="0">
        <Documentation>The focus buildings by gml:id (the CLI's --focus).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="FocusPoints" command="AddFocusPoint"
                            clean_command="RemoveAllFocusPoints"
                            repeat_command="1" number_of_elements_per_command="3"
                            number_of_elements="0">
        <Documentation>Free focus points x, y, z (m) in the reader's local frame, the
        coordinates ParaView shows (the CLI's --focus-point takes the CRS's:
        subtract the field array Origin); none by default, added to the focus
        buildings. A point at a building's bounding-box centre weighs as that
        building by id.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="Landmarks" command="AddLandmark"
                            clean_command="RemoveAllLandmarks"
                            repeat_command="1" number_of_elements_per_command="1"
                            number_of_elements="0">
        <Documentation>Landmark buildings by gml:id: always fully Phong.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Metric" command="SetMetric"
                         number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="3D Euclidean" />
          <Entry value="1" text="Ground 2D" />
          <Entry value="2" text="City block 2D" />
          <Entry value="3" text="Building rank" />
        </EnumerationDomain>
        <Documentation>The distance from a focus.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Zones" command="SetZones"
                            number_of_elements="3" default_values="30 90 200">
        <DoubleRangeDomain name="range" min="0 0 0" max="100000 100000 100000" />
        <Documentation>Zone radii d0 &lt; d1 &lt; d2 (m) of Phong, Gooch and lines for the point metrics.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RankZones" command="SetRankZones"
                         number_of_elements="3" default_values="3 10 30">
        <IntRangeDomain name="range" min="1 1 1" max="100000 100000 100000" />
        <Documentation>Buildings per zone n0, n1, n2 for the rank metric.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Composition" command="SetComposition"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Per point" />
          <Entry value="1" text="Per building" />
        </EnumerationDomain>
        <Documentation>Weights that vary over a building, or one set per building.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MultiFocus" command="SetMultiFocus"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nearest focus" />
          <Entry value="1" text="Inverse distance" />
          <Entry value="2" text="Paper weights" />
        </EnumerationDomain>
        <Documentation>How several foci combine.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="UrbanLens" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
