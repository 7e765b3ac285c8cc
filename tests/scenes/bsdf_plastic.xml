<?xml version="1.0" encoding="utf-8"?>
<!-- Smooth plastic: the defaults, a nonlinear coloured base, a tinted coat of a higher index, and a black base (the coat alone) on floating spheres. Compared with Mitsuba 3 by scripts/compare-mitsuba (tests/scenes/README.md). -->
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
        <point name="center" value="-0.55, 0.1, 0.1"/>
        <float name="radius" value="0.2"/>
        <bsdf type="plastic"/>
    </shape>
    <shape type="sphere">
        <point name="center" value="0, 0.1, 0.1"/>
        <float name="radius" value="0.2"/>
        <bsdf type="plastic">
            <rgb name="diffuse_reflectance" value="0.8, 0.2, 0.1"/>
            <boolean name="nonlinear" value="true"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" value="0.55, 0.1, 0.1"/>
        <float name="radius" value="0.2"/>
        <bsdf type="plastic">
            <rgb name="diffuse_reflectance" value="0.1, 0.3, 0.7"/>
            <rgb name="specular_reflectance" value="0.8, 0.8, 0.5"/>
            <float name="int_ior" value="1.9"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" value="0, 0.55, -0.3"/>
        <float name="radius" value="0.15"/>
        <bsdf type="plastic">
            <rgb name="diffuse_reflectance" value="0, 0, 0"/>
            <string name="int_ior" value="acrylic glass"/>
        </bsdf>
    </shape>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>
</scene>
