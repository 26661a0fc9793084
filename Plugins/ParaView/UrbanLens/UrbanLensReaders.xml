<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="CityGMLBuildingReader"
                 class="vtkUrbanLensCityReader"
                 label="UrbanLens CityGML reader">
      <Documentation short_help="CityGML buildings with their semantics, one partition per building.">
        Reads CityGML 1.0, 2.0 and 3.0 buildings (.gml, .xml, .citygml,
        gzip-compressed .gz) as a partitioned dataset collection with one
        partition per building, named by its gml:id (Multiblock Inspector,
        Extract Block and block selections by building): one polygon cell
        per ring with the cell arrays SurfaceType, SurfaceId, BuildingId,
        BuildingIndex, LOD and more, and the CRS, local origin and
        latitude/longitude as field data. On pvserver the buildings are dealt
        to the ranks round robin.
      </Documentation>
      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            animateable="0"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The CityGML file to read.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="LOD"
                         command="SetLOD"
                         number_of_elements="1"
                         default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="Highest of each building" />
          <Entry value="0" text="LoD0" />
          <Entry value="1" text="LoD1" />
          <Entry value="2" text="LoD2" />
          <Entry value="3" text="LoD3" />
          <Entry value="4" text="LoD4" />
        </EnumerationDomain>
        <Documentation>The level of detail read; buildings without it are left out.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="SrsNameOverride"
                            command="SetSrsNameOverride"
                            number_of_elements="1"
                            default_values="">
        <Documentation>A CRS replacing the file's srsName (for example EPSG:25833); empty uses the file's.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ReadTextures"
                         command="SetReadTextures"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Read the texture coordinates (point array TCoords) and texture file names.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="KeepGoing"
                         command="SetKeepGoing"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Keep the polygons that could be read when the file has errors (the CLI's --keep-going); off, an error gives no output.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="gml xml citygml gz"
                       file_description="CityGML buildings (UrbanLens)" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="CityJSONBuildingReader"
                 class="vtkUrbanLensCityReader"
                 base_proxygroup="sources"
                 base_proxyname="CityGMLBuildingReader"
                 label="UrbanLens CityJSON reader">
      <Documentation short_help="CityJSON buildings with their semantics.">
        Reads CityJSON buildings as partitions with the same arrays and field
        data as the CityGML reader.
      </Documentation>
      <Hints>
        <ReaderFactory extensions="json"
                       file_description="CityJSON buildings (UrbanLens)" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="BuildingPartitioner"
                 class="vtkBuildingPartitioner"
                 label="UrbanLens Buildings As Partitions">
      <Documentation short_help="One partition per building, named by its id.">
        Splits the reader's polygons into a partitioned dataset collection,
        one partitioned dataset per building named by its gml:id, every
        array kept: what the Multiblock Inspector, Extract Block and block
        selections show by building.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The polygons of an UrbanLens module reader or triangulator (cell array BuildingIndex, field array BuildingIds); the plugin's readers give partitions themselves.</Documentation>
      </InputProperty>
      <Hints>
        <ShowInMenu category="UrbanLens" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
