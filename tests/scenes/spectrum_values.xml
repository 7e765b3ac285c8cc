<?xml version="1.0" encoding="utf-8"?>
<!-- Spectra in Mitsuba RGB mode: a reflectance as wavelength:value pairs, one from a .spd file, and an emitter's radiance as pairs. Compared with Mitsuba 3 by scripts/compare-mitsuba (tests/scenes/README.md). -->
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
        <point name="center" value="-0.35, 0.25, 0.0"/>
        <float name="radius" value="0.22"/>
        <bsdf type="diffuse"><spectrum name="reflectance" value="400:0.7, 480:0.6, 550:0.2, 620:0.1, 700:0.15"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" value="0.35, 0.25, 0.0"/>
        <float name="radius" value="0.22"/>
        <bsdf type="diffuse"><spectrum name="reflectance" filename="spectra/orange.spd"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.15"/><rotate y="1" angle="90"/><translate value="-0.98, 0.4, 0"/></transform>
        <emitter type="area"><spectrum name="radiance" value="400:1, 500:4, 600:8, 700:9"/></emitter>
    </shape>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>
</scene>
