<?xml version="1.0" encoding="UTF-8"?>
<!-- Synthetic test file written for UrbanLens: a 10 m x 20 m x 5 m box with
     two WallSurfaces that each turn a corner. W_SE has two planar polygons
     (south and east faces); W_NW is ONE non-planar polygon wrapping the
     north-west corner. No GroundSurface: the footprint must be derived.
     Expected: m = 2 walls, n = 4 planar facades, footprint 200 m2. -->
<core:CityModel xmlns:core="http://www.opengis.net/citygml/2.0" xmlns:bldg="http://www.opengis.net/citygml/building/2.0" xmlns:gml="http://www.opengis.net/gml">
  <gml:boundedBy><gml:Envelope srsName="EPSG:25833" srsDimension="3"><gml:lowerCorner>390000 5820000 30</gml:lowerCorner><gml:upperCorner>390010 5820020 35</gml:upperCorner></gml:Envelope></gml:boundedBy>
  <core:cityObjectMember>
    <bldg:Building gml:id="BentBox">
      <bldg:boundedBy><bldg:WallSurface gml:id="W_SE"><bldg:lod2MultiSurface><gml:MultiSurface>
        <gml:surfaceMember><gml:Polygon gml:id="P_S"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">390000 5820000 30 390010 5820000 30 390010 5820000 35 390000 5820000 35 390000 5820000 30</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember>
        <gml:surfaceMember><gml:Polygon gml:id="P_E"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">390010 5820000 30 390010 5820020 30 390010 5820020 35 390010 5820000 35 390010 5820000 30</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember>
      </gml:MultiSurface></bldg:lod2MultiSurface></bldg:WallSurface></bldg:boundedBy>
      <bldg:boundedBy><bldg:WallSurface gml:id="W_NW"><bldg:lod2MultiSurface><gml:MultiSurface>
        <gml:surfaceMember><gml:Polygon gml:id="P_NW"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">390010 5820020 30 390000 5820020 30 390000 5820000 30 390000 5820000 35 390000 5820020 35 390010 5820020 35 390010 5820020 30</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember>
      </gml:MultiSurface></bldg:lod2MultiSurface></bldg:WallSurface></bldg:boundedBy>
      <bldg:boundedBy><bldg:RoofSurface gml:id="R"><bldg:lod2MultiSurface><gml:MultiSurface>
        <gml:surfaceMember><gml:Polygon gml:id="P_R"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">390000 5820000 35 390010 5820000 35 390010 5820020 35 390000 5820020 35 390000 5820000 35</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember>
      </gml:MultiSurface></bldg:lod2MultiSurface></bldg:RoofSurface></bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
</core:CityModel>
