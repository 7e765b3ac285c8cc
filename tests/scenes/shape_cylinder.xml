<?xml version="1.0" encoding="utf-8"?>
<!-- Cylinders (open tubes): one from p0 to p1 with a radius, one placed by to_world, seen from inside through its open end. Compared with Mitsuba 3 by scripts/compare-mitsuba (tests/scenes/README.md). -->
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

    <shape type="cylinder">
        <point name="p0" value="-0.6, -0.2, -0.2"/>
        <point name="p1" value="-0.1, 0.5, 0.1"/>
        <float name="radius" value="0.12"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.3, 0.8"/></bsdf>
    </shape>
    <shape type="cylinder">
        <transform name="to_world">
            <scale x="0.2" y="0.2" z="0.4"/>
            <rotate x="1" angle="-70"/>
            <translate value="0.4, 0.05, 0.1"/>
        </transform>
        <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.6, 0.2"/></bsdf></bsdf>
    </shape>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>
</scene>
