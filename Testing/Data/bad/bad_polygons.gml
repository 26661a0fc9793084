<?xml version="1.0" encoding="UTF-8"?>
<!-- Hand-written for UrbanLens' bad-input tests: one building whose wall
     polygons are broken in the ways the reader must report. Only W_good is valid. -->
<core:CityModel xmlns:core="http://www.opengis.net/citygml/2.0" xmlns:bldg="http://www.opengis.net/citygml/building/2.0" xmlns:gml="http://www.opengis.net/gml">
  <gml:boundedBy><gml:Envelope srsName="EPSG:25833" srsDimension="3"><gml:lowerCorner>0 0 0</gml:lowerCorner><gml:upperCorner>10 10 10</gml:upperCorner></gml:Envelope></gml:boundedBy>
  <core:cityObjectMember>
    <bldg:Building gml:id="B1">
      <bldg:boundedBy><bldg:WallSurface gml:id="W_good"><bldg:lod2MultiSurface><gml:MultiSurface><gml:surfaceMember>
        <gml:Polygon gml:id="P_good"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">390000 5820000 30 390010 5820000 30 390010 5820000 40 390000 5820000 40 390000 5820000 30</gml:posList></gml:LinearRing></gml:exterior>
          <gml:interior><gml:LinearRing><gml:posList srsDimension="3">390002 5820000 32 390002 5820000 32 390002 5820000 32</gml:posList></gml:LinearRing></gml:interior>
        </gml:Polygon>
      </gml:surfaceMember></gml:MultiSurface></bldg:lod2MultiSurface></bldg:WallSurface></bldg:boundedBy>
      <bldg:boundedBy><bldg:WallSurface gml:id="W_count"><bldg:lod2MultiSurface><gml:MultiSurface><gml:surfaceMember>
        <gml:Polygon gml:id="P_count"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">390010 5820000 30 390010 5820010 30 390010 5820010 40 390010</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon>
      </gml:surfaceMember></gml:MultiSurface></bldg:lod2MultiSurface></bldg:WallSurface></bldg:boundedBy>
      <bldg:boundedBy><bldg:WallSurface gml:id="W_nan"><bldg:lod2MultiSurface><gml:MultiSurface><gml:surfaceMember>
        <gml:Polygon gml:id="P_nan"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">390010 5820010 30 NaN 5820010 30 390000 5820010 40 390010 5820010 30</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon>
      </gml:surfaceMember></gml:MultiSurface></bldg:lod2MultiSurface></bldg:WallSurface></bldg:boundedBy>
      <bldg:boundedBy><bldg:WallSurface gml:id="W_degenerate"><bldg:lod2MultiSurface><gml:MultiSurface><gml:surfaceMember>
        <gml:Polygon gml:id="P_degenerate"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">390000 5820010 30 390000 5820000 30 390000 5820000 30 390000 5820010 30</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon>
      </gml:surfaceMember></gml:MultiSurface></bldg:lod2MultiSurface></bldg:WallSurface></bldg:boundedBy>
      <bldg:boundedBy><bldg:RoofSurface gml:id="R_text"><bldg:lod2MultiSurface><gml:MultiSurface><gml:surfaceMember>
        <gml:Polygon gml:id="P_text"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">390000 5820000 40 abc 5820000 40 390010 5820010 40 390000 5820000 40</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon>
      </gml:surfaceMember></gml:MultiSurface></bldg:lod2MultiSurface></bldg:RoofSurface></bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
</core:CityModel>
