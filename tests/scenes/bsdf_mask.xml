<?xml version="1.0" encoding="utf-8"?>
<!-- Masks and two-faced surfaces: a half-transparent mask over a two-sided diffuse pane, two panes with a different BSDF per side (one seen from the front, one from the back), and an invisible null sphere. Compared with Mitsuba 3 by scripts/compare-mitsuba (tests/scenes/README.md). -->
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
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.35"/>
            <rotate y="1" angle="20"/>
            <translate value="-0.45, 0.15, 0.3"/>
        </transform>
        <bsdf type="mask">
            <float name="opacity" value="0.4"/>
            <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.7, 0.1"/></bsdf></bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.25"/>
            <rotate y="1" angle="200"/>
            <translate value="0.45, 0.3, 0.2"/>
        </transform>
        <bsdf type="twosided">
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.1, 0.1"/></bsdf>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.1, 0.2, 0.8"/></bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.25"/>
            <rotate y="1" angle="-20"/>
            <translate value="0.45, -0.25, 0.2"/>
        </transform>
        <bsdf type="twosided">
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.1, 0.1"/></bsdf>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.1, 0.2, 0.8"/></bsdf>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" value="0, 0.1, 0.5"/>
        <float name="radius" value="0.2"/>
        <bsdf type="null"/>
    </shape>
    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>
</scene>
