<?xml version="1.0" encoding="utf-8"?>
<!-- An orthographic camera looking into the box from above the front, its sensor scaled. Compared with Mitsuba 3 by scripts/compare-mitsuba (tests/scenes/README.md). -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res_x" value="64"/>
    <default name="res_y" value="48"/>
    <path value="include"/>

    <sensor type="orthographic">
        <float name="near_clip" value="0.5"/>
        <transform name="to_world">
            <scale x="1.1" y="1.1"/>
            <lookat origin="0, 0.4, 3.9" target="0, -0.2, 0" up="0, 1, 0"/>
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

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>
</scene>
