<?xml version="1.0" encoding="utf-8"?>
<!-- Smooth conductors: named materials (Au, Cu tinted, Al), eta and k given as RGB, and the perfect mirror (material none) on floating spheres. Compared with Mitsuba 3 by scripts/compare-mitsuba (tests/scenes/README.md). -->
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
        <bsdf type="conductor"><string name="material" value="Au"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" value="0, 0.1, 0.1"/>
        <float name="radius" value="0.2"/>
        <bsdf type="conductor">
            <string name="material" value="Cu"/>
            <rgb name="specular_reflectance" value="0.9, 0.8, 1.0"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" value="0.55, 0.1, 0.1"/>
        <float name="radius" value="0.2"/>
        <bsdf type="conductor">
            <rgb name="eta" value="0.3, 1.2, 2.0"/>
            <rgb name="k" value="3.0, 2.2, 1.5"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" value="-0.3, 0.55, -0.3"/>
        <float name="radius" value="0.15"/>
        <bsdf type="conductor"><string name="material" value="Al"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" value="0.3, 0.55, -0.3"/>
        <float name="radius" value="0.15"/>
        <bsdf type="conductor"><string name="material" value="none"/></bsdf>
    </shape>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>
</scene>
