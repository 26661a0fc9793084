<?xml version="1.0" encoding="UTF-8"?>
<!-- Synthetic test file written for UrbanLens: a building with a roof and a
     ground surface but no WallSurface, so it has no facades to show. -->
<core:CityModel xmlns:core="http://www.opengis.net/citygml/2.0" xmlns:bldg="http://www.opengis.net/citygml/building/2.0" xmlns:gml="http://www.opengis.net/gml">
  <gml:boundedBy><gml:Envelope srsName="EPSG:25833" srsDimension="3"><gml:lowerCorner>390000 5820000 30</gml:lowerCorner><gml:upperCorner>390010 5820010 33</gml:upperCorner></gml:Envelope></gml:boundedBy>
  <core:cityObjectMember>
    <bldg:Building gml:id="Carport">
      <bldg:boundedBy><bldg:RoofSurface gml:id="R"><bldg:lod2MultiSurface><gml:MultiSurface><gml:surfaceMember>
        <gml:Polygon gml:id="P_R"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">390000 5820000 33 390010 5820000 33 390010 5820010 33 390000 5820010 33 390000 5820000 33</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon>
      </gml:surfaceMember></gml:MultiSurface></bldg:lod2MultiSurface></bldg:RoofSurface></bldg:boundedBy>
      <bldg:boundedBy><bldg:GroundSurface gml:id="G"><bldg:lod2MultiSurface><gml:MultiSurface><gml:surfaceMember>
        <gml:Polygon gml:id="P_G"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">390000 5820000 30 390000 5820010 30 390010 5820010 30 390010 5820000 30 390000 5820000 30</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon>
      </gml:surfaceMember></gml:MultiSurface></bldg:lod2MultiSurface></bldg:GroundSurface></bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
</core:CityModel>
