<?xml version="1.0" encoding="utf-8"?>
<!-- The path tracer with the emitters hidden from the camera, wrapped in the moment integrator. Compared with Mitsuba 3 by scripts/compare-mitsuba (tests/scenes/README.md). -->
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

    <shape type="sphere">
        <point name="center" value="0, 0.3, 0"/>
        <float name="radius" value="0.25"/>
        <bsdf type="conductor"/>
    </shape>

    <integrator type="moment">
        <integrator type="path">
            <integer name="max_depth" value="6"/>
            <boolean name="hide_emitters" value="true"/>
        </integrator>
    </integrator>
</scene>
