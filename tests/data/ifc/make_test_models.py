#!/usr/bin/env python3
"""Writes the small IFC4 models of the IFC import's tests (tests/data/ifc/SOURCE.md): kinds.ifc,
one element of each kind rubicon imports with known sizes, placements, materials and storeys, and
open-surface.ifc, a slab that is a surface and not a solid. Their frame (project, units, contexts)
follows the ISO example wall-standard-case.ifc. Run it from this folder; the output is committed."""

HEADER = """ISO-10303-21;
HEADER;
FILE_DESCRIPTION(('ViewDefinition [ReferenceView]'),'2;1');
FILE_NAME('{name}','2026-12-18T00:00:00',('rubicon tests'),('rubicon'),'make_test_models.py','make_test_models.py','None');
FILE_SCHEMA(('IFC4'));
ENDSEC;
DATA;
#1=IFCPROJECT('3KEb34nozBu9ezspX8gM9d',$,'Test project',$,$,$,$,(#10),#2);
#2=IFCUNITASSIGNMENT((#3,#4));
#3=IFCSIUNIT(*,.LENGTHUNIT.,.MILLI.,.METRE.);
#4=IFCSIUNIT(*,.PLANEANGLEUNIT.,$,.RADIAN.);
#10=IFCGEOMETRICREPRESENTATIONCONTEXT($,'Model',3,0.0001,#11,$);
#11=IFCAXIS2PLACEMENT3D(#12,$,$);
#12=IFCCARTESIANPOINT((0.,0.,0.));
#13=IFCGEOMETRICREPRESENTATIONSUBCONTEXT('Body','Model',*,*,*,*,#10,$,.MODEL_VIEW.,$);
#20=IFCBUILDING('0Cd2Mw3cP09wW6qWHK8v2f',$,'Test building',$,$,#21,$,$,.ELEMENT.,$,$,$);
#21=IFCLOCALPLACEMENT($,#11);
#22=IFCRELAGGREGATES('2G17HB5orFmhdpTVYmbgKL',$,$,$,#1,(#20));
#30=IFCBUILDINGSTOREY('1xS3BCk291UvhgP2dvN001',$,'Ground',$,$,#21,$,$,.ELEMENT.,0.);
#31=IFCBUILDINGSTOREY('1xS3BCk291UvhgP2dvN002',$,'First',$,$,#21,$,$,.ELEMENT.,3000.);
#32=IFCRELAGGREGATES('2G17HB5orFmhdpTVYmbg01',$,$,$,#20,(#30,#31));
"""

FOOTER = "ENDSEC;\nEND-ISO-10303-21;\n"


class Model:
    def __init__(self):
        self.lines = []
        self.next = 100

    def add(self, text):
        n = self.next
        self.next += 1
        self.lines.append(f"#{n}={text};")
        return n

    def placement(self, x, y, z, refdir=(1.0, 0.0)):
        p = self.add(f"IFCCARTESIANPOINT(({x:.1f},{y:.1f},{z:.1f}))")
        a = self.add("IFCDIRECTION((0.,0.,1.))")
        r = self.add(f"IFCDIRECTION(({refdir[0]:.1f},{refdir[1]:.1f},0.))")
        ax = self.add(f"IFCAXIS2PLACEMENT3D(#{p},#{a},#{r})")
        return self.add(f"IFCLOCALPLACEMENT(#21,#{ax})")

    def box(self, xdim, ydim, depth):
        """A rectangle centred on the placement, extruded up by depth."""
        o = self.add("IFCCARTESIANPOINT((0.,0.))")
        p2 = self.add(f"IFCAXIS2PLACEMENT2D(#{o},$)")
        prof = self.add(f"IFCRECTANGLEPROFILEDEF(.AREA.,$,#{p2},{xdim:.1f},{ydim:.1f})")
        d = self.add("IFCDIRECTION((0.,0.,1.))")
        solid = self.add(f"IFCEXTRUDEDAREASOLID(#{prof},$,#{d},{depth:.1f})")
        rep = self.add(f"IFCSHAPEREPRESENTATION(#13,'Body','SweptSolid',(#{solid}))")
        return self.add(f"IFCPRODUCTDEFINITIONSHAPE($,$,(#{rep}))")

    def material(self, name, elements):
        m = self.add(f"IFCMATERIAL('{name}',$,$)")
        self.add(f"IFCRELASSOCIATESMATERIAL('{gid('M', m)}',$,$,$,({','.join('#%d' % e for e in elements)}),#{m})")

    def text(self, name):
        return HEADER.format(name=name) + "\n".join(self.lines) + "\n" + FOOTER


def gid(prefix, n):
    return (prefix + "0000000000000000000000" + str(n))[-22:]


def kinds():
    m = Model()
    storey1, storey2 = [], []
    # name, class, extra attributes after Tag, (x, y, z), refdir, (xdim, ydim, depth)
    def element(cls, name, where, size, refdir=(1.0, 0.0), extra="$", shape=True):
        pl = m.placement(*where, refdir)
        rep = f"#{m.box(*size)}" if shape else "$"
        n = m.next
        return m.add(f"{cls}('{gid('E', n)}',$,'{name}',$,$,#{pl},{rep},$,{extra})")

    footing = element("IFCFOOTING", "F1", (0, 0, -500), (1000, 1000, 500), extra=".PAD_FOOTING.")
    column = element("IFCCOLUMN", "C1", (0, 0, 0), (400, 400, 3000))
    wall = element("IFCWALL", "W1", (3000, 0, 0), (5000, 200, 3000), refdir=(0.0, 1.0))
    beam = element("IFCBEAM", "B1", (0, 2500, 2500), (5000, 300, 500))
    stair = element("IFCSTAIR", "ST1", (-3000, 0, 0), None, extra=".STRAIGHT_RUN_STAIR.", shape=False)
    flight = element("IFCSTAIRFLIGHT", "ST1 flight", (-3000, 0, 0), (1000, 3000, 1500), extra="10,9,150.,300.,.STRAIGHT.")
    m.add(f"IFCRELAGGREGATES('{gid('A', m.next)}',$,$,$,#{stair},(#{flight}))")
    door = element("IFCDOOR", "D1", (3000, 0, 0), None, extra="2100.,900.,.DOOR.,.SINGLE_SWING_LEFT.,$", shape=False)
    storey1 += [footing, column, wall, beam, stair, door]

    slab = element("IFCSLAB", "S1", (1000, 1000, 3000), (6000, 4000, 200), extra=".FLOOR.")
    weight = m.add("IFCQUANTITYWEIGHT('GrossWeight',$,$,12000.,$)")
    volume = m.add("IFCQUANTITYVOLUME('NetVolume',$,$,4.8,$)")
    qto = m.add(f"IFCELEMENTQUANTITY('{gid('Q', m.next)}',$,'Qto_SlabBaseQuantities',$,$,(#{weight},#{volume}))")
    m.add(f"IFCRELDEFINESBYPROPERTIES('{gid('P', m.next)}',$,$,$,(#{slab}),#{qto})")
    truss = element("IFCELEMENTASSEMBLY", "A1", (0, -3000, 3000), None, extra=".FACTORY.,.TRUSS.", shape=False)
    plate1 = element("IFCPLATE", "A1 plate 1", (0, -3000, 3000), (2000, 100, 1000))
    plate2 = element("IFCPLATE", "A1 plate 2", (0, -2500, 3000), (2000, 100, 1000))
    m.add(f"IFCRELAGGREGATES('{gid('A', m.next)}',$,$,$,#{truss},(#{plate1},#{plate2}))")
    member = element("IFCMEMBER", "M1", (-1000, -1000, 3000), (100, 100, 2000))
    storey2 += [slab, truss, member]

    m.add(f"IFCRELCONTAINEDINSPATIALSTRUCTURE('{gid('C', 1)}',$,$,$,({','.join('#%d' % e for e in storey1)}),#30)")
    m.add(f"IFCRELCONTAINEDINSPATIALSTRUCTURE('{gid('C', 2)}',$,$,$,({','.join('#%d' % e for e in storey2)}),#31)")
    m.material("Concrete C30/37", [footing, column, slab, flight])
    m.material("Masonry - Brick", [wall])
    m.material("S355", [beam])
    m.material("Glulam GL24h", [plate1, plate2])
    m.material("Unobtainium", [member])
    return m.text("kinds.ifc")


def open_surface():
    m = Model()
    pl = m.placement(0, 0, 0)
    pts = [m.add(f"IFCCARTESIANPOINT(({x:.1f},{y:.1f},0.))") for x, y in [(0, 0), (4000, 0), (4000, 3000), (0, 3000)]]
    loop = m.add(f"IFCPOLYLOOP(({','.join('#%d' % p for p in pts)}))")
    bound = m.add(f"IFCFACEOUTERBOUND(#{loop},.T.)")
    face = m.add(f"IFCFACE((#{bound}))")
    shell = m.add(f"IFCOPENSHELL((#{face}))")
    surface = m.add(f"IFCSHELLBASEDSURFACEMODEL((#{shell}))")
    rep = m.add(f"IFCSHAPEREPRESENTATION(#13,'Body','SurfaceModel',(#{surface}))")
    shape = m.add(f"IFCPRODUCTDEFINITIONSHAPE($,$,(#{rep}))")
    slab = m.add(f"IFCSLAB('{gid('E', m.next)}',$,'Open slab',$,$,#{pl},#{shape},$,.FLOOR.)")
    wpl = m.placement(0, 5000, 0)
    wall = m.add(f"IFCWALL('{gid('E', m.next)}',$,'Good wall',$,$,#{wpl},#{m.box(5000, 200, 3000)},$,$)")
    m.add(f"IFCRELCONTAINEDINSPATIALSTRUCTURE('{gid('C', 1)}',$,$,$,(#{slab},#{wall}),#30)")
    m.material("Concrete", [slab, wall])
    return m.text("open-surface.ifc")


if __name__ == "__main__":
    for name, text in [("kinds.ifc", kinds()), ("open-surface.ifc", open_surface())]:
        with open(name, "w", newline="\n") as f:
            f.write(text)
