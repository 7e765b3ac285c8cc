<?xml version="1.0" encoding="utf-8"?>
<!-- Instancing: one shape group (a cube, a sphere and a rectangle, each with its BSDF) placed four times:
     rotated and scaled uniformly, scaled non-uniformly (the sphere becomes an ellipsoid), mirrored, and
     with a matrix; a second group holds a sphere that its instance squashes. Compared with Mitsuba 3 by
     scripts/compare-mitsuba (tests/scenes/README.md). -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res_x" value="64"/>
    <default name="res_y" value="48"/>
    <path value="include"/>

    <sensor type="perspective">
        <float name="fov" value="39.3"/>
        <string name="fov_axis" value="smaller"/>
        <transform name="to_world">
            <lookat origin="0, 0, 3.9" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res_x"/>
            <integer name="height" value="$res_y"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <include filename="room.xml"/>

    <!-- The group, in its own space: a cube of side 1 centred at the origin, a sphere above it and a
         rectangle beside it. Nothing of it is rendered except through the instances below. -->
    <shape type="shapegroup" id="totem">
        <shape type="cube">
            <transform name="to_world">
                <scale value="0.5"/>
            </transform>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.45, 0.15"/></bsdf>
        </shape>
        <shape type="sphere">
            <point name="center" value="0, 0.9, 0"/>
            <float name="radius" value="0.4"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.35, 0.85"/></bsdf>
        </shape>
        <shape type="rectangle">
            <transform name="to_world">
                <scale x="0.3" y="0.6"/>
                <translate x="0.9"/>
            </transform>
            <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.75, 0.3"/></bsdf></bsdf>
        </shape>
    </shape>

    <!-- Rotated and scaled uniformly, top left. -->
    <shape type="instance">
        <ref id="totem"/>
        <transform name="to_world">
            <scale value="0.25"/>
            <rotate y="1" angle="30"/>
            <translate value="-0.55, 0.15, 0.2"/>
        </transform>
    </shape>
    <!-- Scaled non-uniformly and tilted, at the back. -->
    <shape type="instance">
        <ref id="totem"/>
        <transform name="to_world">
            <scale x="0.35" y="0.15" z="0.2"/>
            <rotate x="1" angle="20"/>
            <rotate z="1" angle="35"/>
            <translate value="0.0, 0.35, -0.45"/>
        </transform>
    </shape>
    <!-- Mirrored in x, top right: normals stay outward (the inverse transpose, as in Mitsuba). -->
    <shape type="instance">
        <ref id="totem"/>
        <transform name="to_world">
            <scale x="-0.2" y="0.25" z="0.2"/>
            <rotate y="1" angle="-40"/>
            <translate value="0.55, 0.1, 0.1"/>
        </transform>
    </shape>
    <!-- Given as a matrix (a shear), small, in front. -->
    <shape type="instance">
        <ref id="totem"/>
        <transform name="to_world">
            <matrix value="0.12 0.05 0 0.05   0 0.12 0 -0.45   0 0 0.12 0.7   0 0 0 1"/>
        </transform>
    </shape>
    <!-- A second group, declared after the instances above: a Lambertian sphere, squashed into an
         ellipsoid below the ceiling at the back. -->
    <shape type="shapegroup" id="lens">
        <shape type="sphere">
            <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.7, 0.2"/></bsdf>
        </shape>
    </shape>
    <shape type="instance">
        <ref id="lens"/>
        <transform name="to_world">
            <scale x="0.3" y="0.08" z="0.12"/>
            <translate value="0, 0.72, -0.7"/>
        </transform>
    </shape>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>
</scene>
