#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
# Usage: python3 Testing/Data/generate_reader_cases.py Testing/Data
# Writes the synthetic reader test files (run once; the files are committed).
import sys
HEAD='''<?xml version="1.0" encoding="UTF-8"?>
<!-- Synthetic test file written for UrbanLens: %s -->
<core:CityModel xmlns:core="http://www.opengis.net/citygml/2.0" xmlns:bldg="http://www.opengis.net/citygml/building/2.0" xmlns:gml="http://www.opengis.net/gml" xmlns:gen="http://www.opengis.net/citygml/generics/2.0">
  <gml:boundedBy><gml:Envelope srsName="%s" srsDimension="3"><gml:lowerCorner>%s</gml:lowerCorner><gml:upperCorner>%s</gml:upperCorner></gml:Envelope></gml:boundedBy>
'''
def poly(pts, pid=None, fmt='%.3f'):
    pts=pts+[pts[0]]
    s=' '.join(' '.join(fmt % v for v in p) for p in pts)
    i=' gml:id="%s"'%pid if pid else ''
    return '<gml:Polygon%s><gml:exterior><gml:LinearRing><gml:posList srsDimension="3">%s</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon>'%(i,s)
def box(x0,y0,z0,dx,dy,dz):
    """Faces of an axis-aligned box, counter-clockwise seen from outside: 4 walls, roof, ground."""
    a=(x0,y0,z0); b=(x0+dx,y0,z0); c=(x0+dx,y0+dy,z0); d=(x0,y0+dy,z0)
    A=(x0,y0,z0+dz); B=(x0+dx,y0,z0+dz); C=(x0+dx,y0+dy,z0+dz); D=(x0,y0+dy,z0+dz)
    walls=[[a,b,B,A],[b,c,C,B],[c,d,D,C],[d,a,A,D]]
    roof=[A,B,C,D]; ground=[a,d,c,b]
    return walls,roof,ground
def solid(polys,lod):
    m=''.join('<gml:surfaceMember>%s</gml:surfaceMember>'%p for p in polys)
    return '<bldg:lod%dSolid><gml:Solid><gml:exterior><gml:CompositeSurface>%s</gml:CompositeSurface></gml:exterior></gml:Solid></bldg:lod%dSolid>'%(lod,m,lod)
def surface(kind,polys,sid=None,lod=2):
    i=' gml:id="%s"'%sid if sid else ''
    m=''.join('<gml:surfaceMember>%s</gml:surfaceMember>'%p for p in polys)
    return '<bldg:boundedBy><bldg:%s%s><bldg:lod%dMultiSurface><gml:MultiSurface>%s</gml:MultiSurface></bldg:lod%dMultiSurface></bldg:%s></bldg:boundedBy>\n'%(kind,i,lod,m,lod,kind)
def building(bid,body):
    return '  <core:cityObjectMember><bldg:Building gml:id="%s">\n%s\n  </bldg:Building></core:cityObjectMember>\n'%(bid,body)
END='</core:CityModel>\n'

def write(name,text): open(name,'w').write(text)

out=sys.argv[1]
# 1. LoD1 blocks without thematic surfaces, one written inside out.
w,r,g=box(390000,5820000,30,10,20,5)
outward=[poly(p) for p in w+[r,g]]
w2,r2,g2=box(390020,5820000,30,8,8,12)
inward=[poly(list(reversed(p))) for p in w2+[r2,g2]]
# 2. an L-shaped LoD2 block with an overhang: the upper storey sticks out 2 m to the south.
t=HEAD%('three LoD1/LoD2 buildings given only as gml:Solid, no thematic surfaces. Block A: 10 x 20 x 5 m box, rings counter-clockwise from outside; block B: 8 x 8 x 12 m box written inside out (every ring reversed); block C: a LoD2 solid, 6 x 6 x 3 m ground storey under a 6 x 8 x 3 m upper storey sticking out 2 m to the south (its underside faces down 3 m above the ground)','EPSG:25833','390000 5819998 30','390040 5820020 42')
t+=building('BlockA',solid(outward,1))
t+=building('BlockB',solid(inward,1))
# block C: ground storey x 390030..036, y 5820000..006, z 30..33; upper x same, y 5819998..006, z 33..36
x0,x1,y0,y1,yo=390030,390036,5820000,5820006,5819998
z0,z1,z2=30,33,36
P=[]
P.append([(x0,y0,z0),(x0,y1,z0),(x1,y1,z0),(x1,y0,z0)])  # ground (down)
P.append([(x0,yo,z2),(x1,yo,z2),(x1,y1,z2),(x0,y1,z2)])  # roof (up)
P.append([(x0,yo,z1),(x0,y0,z1),(x1,y0,z1),(x1,yo,z1)])  # overhang underside (down)
P.append([(x0,y0,z0),(x1,y0,z0),(x1,y0,z1),(x0,y0,z1)])  # south wall, ground storey
P.append([(x0,yo,z1),(x1,yo,z1),(x1,yo,z2),(x0,yo,z2)])  # south wall, upper storey
P.append([(x1,y1,z0),(x0,y1,z0),(x0,y1,z2),(x1,y1,z2)])  # north wall
P.append([(x1,y0,z0),(x1,y1,z0),(x1,y1,z2),(x1,yo,z2),(x1,yo,z1),(x1,y0,z1)])  # east wall
P.append([(x0,y1,z0),(x0,y0,z0),(x0,y0,z1),(x0,yo,z1),(x0,yo,z2),(x0,y1,z2)])  # west wall
t+=building('BlockC',solid([poly(p) for p in P],2))
t+=END
write(out+'/solids_without_surfaces.gml',t)

# 3. surface identity
w,r,g=box(390000,5820000,30,10,10,5)
t=HEAD%('surface identity. Building Ids: its four walls are ONE WallSurface without gml:id holding 4 polygons; its roof is a RoofSurface without gml:id; its ground has gml:id G1. Building Dups: 4 WallSurfaces that all carry gml:id "W_dup" (invalid GML, as some exports write it), their polygons also sharing one id "P_dup"','EPSG:25833','390000 5820000 30','390030 5820010 35')
t+=building('Ids',surface('WallSurface',[poly(p) for p in w])+surface('RoofSurface',[poly(r)])+surface('GroundSurface',[poly(g)],'G1'))
w,r,g=box(390020,5820000,30,10,10,5)
t+=building('Dups',''.join(surface('WallSurface',[poly(p,'P_dup')],'W_dup') for p in w)+surface('RoofSurface',[poly(r)],'R2')+surface('GroundSurface',[poly(g)],'G2'))
t+=END
write(out+'/surface_ids.gml',t)

# ---- plausibility cases
def boxfile(name, comment, srs, buildings, order=lambda p: p, fmt='%.3f'):
    t=HEAD%(comment,srs,'0 0 0','0 0 0')
    for bid,(x0,y0,z0,dx,dy,dz) in buildings:
        w,r,g=box(x0,y0,z0,dx,dy,dz)
        body=''.join(surface('WallSurface',[poly([order(q) for q in p],fmt=fmt)],bid+'_W%d'%i) for i,p in enumerate(w))
        body+=surface('RoofSurface',[poly([order(q) for q in r],fmt=fmt)],bid+'_R')+surface('GroundSurface',[poly([order(q) for q in g],fmt=fmt)],bid+'_G')
        t+=building(bid,body)
    t+=END
    write(out+'/'+name,t)
import math
# Gauss-Krueger metres (zone 4, Bavaria) under a geographic srsName.
boxfile('geographic_metres.gml','declares EPSG:4326 (degrees) but holds DHDN Gauss-Krueger zone 4 metres: a 10 x 20 x 5 m box at E 4490663, N 5322007','EPSG:4326',[('GKBox',(4490663,5322007,500,10,20,5))])
# Degrees written longitude first. Offsets for 10 m east / 20 m north from the GRS80 radii
# (meridian M, prime vertical N) at the corner latitude.
def deg_box(lat,lon,h,dx,dy,dz):
    a=6378137.0; f=1/298.257222101; e2=f*(2-f); s=math.sin(math.radians(lat))
    N=a/math.sqrt(1-e2*s*s); M=a*(1-e2)/(1-e2*s*s)**1.5
    return (lon,lat,h,math.degrees(dx/(N*math.cos(math.radians(lat)))),math.degrees(dy/M),dz)
tokyo=deg_box(35.681,139.767,40,10,20,5)
boxfile('lonlat_tokyo.gml','declares EPSG:4326 (latitude first) but writes longitude first: a 10 m (east) x 20 m (north) x 5 m box at latitude 35.681, longitude 139.767 (corner offsets from the GRS80 meridian and prime-vertical radii); longitudes beyond 90 show the order','EPSG:4326',[('Tokyo',tokyo)],fmt='%.10f')
berlin=[('Berlin%d'%i,deg_box(52.5+0.001*i,13.4,40,10,20,5)) for i in range(3)]
boxfile('lonlat_berlin.gml','declares EPSG:4326 (latitude first) but writes longitude first: three 10 m (east) x 20 m (north) x 5 m boxes at latitude 52.500, 52.501, 52.502, longitude 13.4, rings counter-clockwise seen from outside; every value is a valid latitude, only the ring orientation shows the order','EPSG:4326',berlin,fmt='%.10f')
# and the same boxes in the declared order, as a control
boxfile('latlon_berlin.gml','three 10 m (east) x 20 m (north) x 5 m boxes at latitude 52.500, 52.501, 52.502, longitude 13.4, EPSG:4326 latitude first as declared (the control for lonlat_berlin.gml)','EPSG:4326',berlin,order=lambda p:(p[1],p[0],p[2]),fmt='%.10f')
# UTM written northing first.
boxfile('northing_first.gml','declares EPSG:25833 and writes northing before easting: a 10 m (east) x 20 m (north) x 5 m box at E 390000, N 5820000 (Berlin)','EPSG:25833',[('NorthFirst',(390000,5820000,30,10,20,5))],order=lambda p:(p[1],p[0],p[2]))
# A building with absurd coordinates next to a good one.
t=HEAD%('two buildings in EPSG:25833: Good is a 10 x 10 x 5 m box at E 390000, N 5820000; Absurd has a corner at 1e15 (a unit or export error)','EPSG:25833','0 0 0','0 0 0')
w,r,g=box(390000,5820000,30,10,10,5)
t+=building('Good',''.join(surface('WallSurface',[poly(p)],'G_W%d'%i) for i,p in enumerate(w))+surface('RoofSurface',[poly(r)],'G_R')+surface('GroundSurface',[poly(g)],'G_G'))
w,r,g=box(390020,5820000,30,10,10,5)
w[0][2]=(1e15,5820000,35)
t+=building('Absurd',''.join(surface('WallSurface',[poly(p,fmt='%.1f')],'A_W%d'%i) for i,p in enumerate(w))+surface('RoofSurface',[poly(r)],'A_R')+surface('GroundSurface',[poly(g)],'A_G'))
t+=END
write(out+'/absurd_coordinates.gml',t)
# US survey feet (EPSG:2263, NAD83 / New York Long Island (ftUS)): a 10 x 20 x 5 m box, written in feet.
ft=1200.0/3937.0
boxfile('us_feet.gml','EPSG:2263 (NAD83 / New York Long Island, US survey feet; heights in the same feet): a 10 m x 20 m x 5 m box written in US survey feet (1 ftUS = 1200/3937 m) near E 987000 ftUS, N 211000 ftUS (Manhattan)','EPSG:2263',[('Feet',(987000,211000,30/ft,10/ft,20/ft,5/ft))],fmt='%.6f')

# ---- attributes
w,r,g=box(390000,5820000,30,10,10,5)
attrs='''<gml:name>Rathaus</gml:name>
<bldg:class codeSpace="x">1000</bldg:class>
<bldg:function>31001_3010</bldg:function>
<bldg:function>31001_2000</bldg:function>
<gen:stringAttribute name="Landmark"><gen:value> yes </gen:value></gen:stringAttribute>
<gen:intAttribute name="Floors"><gen:value>4</gen:value></gen:intAttribute>
<gen:doubleAttribute name="Eaves"><gen:value>12.5</gen:value></gen:doubleAttribute>
<bldg:yearOfConstruction>1911</bldg:yearOfConstruction>
<bldg:roofType>1000</bldg:roofType>
<bldg:measuredHeight uom="m">5.0</bldg:measuredHeight>
<bldg:storeysAboveGround>4</bldg:storeysAboveGround>
'''
body=attrs+surface('WallSurface',[poly(w[0])],'A_W0').replace('<bldg:WallSurface gml:id="A_W0">','<bldg:WallSurface gml:id="A_W0"><gml:name>not a building attribute</gml:name>')
body+=''.join(surface('WallSurface',[poly(p)],'A_W%d'%(i+1)) for i,p in enumerate(w[1:]))+surface('RoofSurface',[poly(r)],'A_R')+surface('GroundSurface',[poly(g)],'A_G')
w2,r2,g2=box(390000,5820010,30,10,10,5)
part='<bldg:consistsOfBuildingPart><bldg:BuildingPart gml:id="A_part"><gen:stringAttribute name="PartUse"><gen:value>shop</gen:value></gen:stringAttribute>'
part+=''.join(surface('WallSurface',[poly(p)],'AP_W%d'%i) for i,p in enumerate(w2))+surface('RoofSurface',[poly(r2)],'AP_R')+surface('GroundSurface',[poly(g2)],'AP_G')
part+='</bldg:BuildingPart></bldg:consistsOfBuildingPart>'
w3,r3,g3=box(390020,5820000,30,10,10,5)
t=HEAD%('building attributes in the CityGML 2.0 encoding. Building A has gml:name Rathaus, class 1000, two function values (31001_3010, 31001_2000), generic attributes Landmark="yes" (string, padded with spaces), Floors=4 (int), Eaves=12.5 (double), yearOfConstruction 1911, roofType 1000, measuredHeight 5.0, storeysAboveGround 4, and a WallSurface with its own gml:name (not a building attribute); its BuildingPart A_part has PartUse="shop". Building B has none','EPSG:25833','0 0 0','0 0 0')
t+=building('A',body+part)
t+=building('B',''.join(surface('WallSurface',[poly(p)],'B_W%d'%i) for i,p in enumerate(w3))+surface('RoofSurface',[poly(r3)],'B_R')+surface('GroundSurface',[poly(g3)],'B_G'))
t+=END
write(out+'/attributes.gml',t)

# ---- the same polygons inline twice: first in lod2Solid (no semantics), then in the thematic surfaces
w,r,g=box(390000,5820000,30,10,10,5)
ids=['RP_W%d'%i for i in range(4)]+['RP_R','RP_G']
faces=w+[r,g]
solidxml=solid([poly(f,pid) for f,pid in zip(faces,ids)],2)
body=solidxml+''.join(surface('WallSurface',[poly(f,pid)],'RS_W%d'%i) for i,(f,pid) in enumerate(zip(w,ids)))
body+=surface('RoofSurface',[poly(r,'RP_R')],'RS_R')+surface('GroundSurface',[poly(g,'RP_G')],'RS_G')
t=HEAD%('every polygon of a 10 x 10 x 5 m box written twice inline with the same gml:id and coordinates: first in lod2Solid (no semantics), then in its WallSurface/RoofSurface/GroundSurface','EPSG:25833','390000 5820000 30','390010 5820010 35')
t+=building('Repeated',body)+END
write(out+'/repeated_polygons.gml',t)
