<?xml version="1.0" encoding="utf-8"?>
<!-- A spot light with a soft edge (cutoff 25 degrees, full beam to 15) shining down past the spheres. Compared with Mitsuba 3 by scripts/compare-mitsuba (tests/scenes/README.md). -->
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

    <emitter type="spot">
        <rgb name="intensity" value="4, 3.5, 3"/>
        <float name="cutoff_angle" value="25"/>
        <float name="beam_width" value="15"/>
        <transform name="to_world">
            <lookat origin="-0.6, 0.8, 0.6" target="0.2, -1, -0.3" up="0, 1, 0"/>
        </transform>
    </emitter>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>
</scene>
