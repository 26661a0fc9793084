<?xml version="1.0" encoding="UTF-8"?>
<!-- Synthetic test file written for UrbanLens: a flat-roofed box 10 m (east) x 20 m (north) x 5 m,
     south-west corner at latitude 35.681, longitude 139.767, ellipsoidal height 40.0 m, in the
     geographic CRS EPSG:6697 (JGD2011 + height, latitude first). Corner offsets were computed
     with the GRS80 meridian radius M = 6357144.254 m and prime-vertical radius N = 6385412.434 m. -->
<core:CityModel xmlns:core="http://www.opengis.net/citygml/2.0" xmlns:bldg="http://www.opengis.net/citygml/building/2.0" xmlns:gml="http://www.opengis.net/gml">
  <gml:boundedBy><gml:Envelope srsName="http://www.opengis.net/def/crs/EPSG/0/6697" srsDimension="3"><gml:lowerCorner>35.681 139.767 40.0</gml:lowerCorner><gml:upperCorner>35.68118025634537 139.7671104662286 45.0</gml:upperCorner></gml:Envelope></gml:boundedBy>
  <core:cityObjectMember>
    <bldg:Building gml:id="LatLonBox">
      <bldg:boundedBy><bldg:WallSurface gml:id="W0"><bldg:lod2MultiSurface><gml:MultiSurface><gml:surfaceMember>
        <gml:Polygon gml:id="W0_poly"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">35.6810000000 139.7670000000 40.000 35.6810000000 139.7671104662 40.000 35.6810000000 139.7671104662 45.000 35.6810000000 139.7670000000 45.000 35.6810000000 139.7670000000 40.000</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon>
      </gml:surfaceMember></gml:MultiSurface></bldg:lod2MultiSurface></bldg:WallSurface></bldg:boundedBy>
      <bldg:boundedBy><bldg:WallSurface gml:id="W1"><bldg:lod2MultiSurface><gml:MultiSurface><gml:surfaceMember>
        <gml:Polygon gml:id="W1_poly"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">35.6810000000 139.7671104662 40.000 35.6811802563 139.7671104662 40.000 35.6811802563 139.7671104662 45.000 35.6810000000 139.7671104662 45.000 35.6810000000 139.7671104662 40.000</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon>
      </gml:surfaceMember></gml:MultiSurface></bldg:lod2MultiSurface></bldg:WallSurface></bldg:boundedBy>
      <bldg:boundedBy><bldg:WallSurface gml:id="W2"><bldg:lod2MultiSurface><gml:MultiSurface><gml:surfaceMember>
        <gml:Polygon gml:id="W2_poly"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">35.6811802563 139.7671104662 40.000 35.6811802563 139.7670000000 40.000 35.6811802563 139.7670000000 45.000 35.6811802563 139.7671104662 45.000 35.6811802563 139.7671104662 40.000</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon>
      </gml:surfaceMember></gml:MultiSurface></bldg:lod2MultiSurface></bldg:WallSurface></bldg:boundedBy>
      <bldg:boundedBy><bldg:WallSurface gml:id="W3"><bldg:lod2MultiSurface><gml:MultiSurface><gml:surfaceMember>
        <gml:Polygon gml:id="W3_poly"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">35.6811802563 139.7670000000 40.000 35.6810000000 139.7670000000 40.000 35.6810000000 139.7670000000 45.000 35.6811802563 139.7670000000 45.000 35.6811802563 139.7670000000 40.000</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon>
      </gml:surfaceMember></gml:MultiSurface></bldg:lod2MultiSurface></bldg:WallSurface></bldg:boundedBy>
      <bldg:boundedBy><bldg:GroundSurface gml:id="G0"><bldg:lod2MultiSurface><gml:MultiSurface><gml:surfaceMember>
        <gml:Polygon gml:id="G0_poly"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">35.6810000000 139.7670000000 40.000 35.6811802563 139.7670000000 40.000 35.6811802563 139.7671104662 40.000 35.6810000000 139.7671104662 40.000 35.6810000000 139.7670000000 40.000</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon>
      </gml:surfaceMember></gml:MultiSurface></bldg:lod2MultiSurface></bldg:GroundSurface></bldg:boundedBy>
      <bldg:boundedBy><bldg:RoofSurface gml:id="R0"><bldg:lod2MultiSurface><gml:MultiSurface><gml:surfaceMember>
        <gml:Polygon gml:id="R0_poly"><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">35.6810000000 139.7670000000 45.000 35.6810000000 139.7671104662 45.000 35.6811802563 139.7671104662 45.000 35.6811802563 139.7670000000 45.000 35.6810000000 139.7670000000 45.000</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon>
      </gml:surfaceMember></gml:MultiSurface></bldg:lod2MultiSurface></bldg:RoofSurface></bldg:boundedBy>
    </bldg:Building>
  </core:cityObjectMember>
</core:CityModel>
