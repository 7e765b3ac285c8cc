<?xml version="1.0" encoding="utf-8"?>
<!-- Smooth dielectrics: exact Fresnel with named media (water in air, diamond), numeric indices with tints, an index below its surroundings, and a thin pane (thindielectric) on floating shapes. Compared with Mitsuba 3 by scripts/compare-mitsuba (tests/scenes/README.md). -->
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
        <bsdf type="dielectric">
            <string name="int_ior" value="water"/>
            <string name="ext_ior" value="air"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" value="0, 0.1, 0.1"/>
        <float name="radius" value="0.2"/>
        <bsdf type="dielectric">
            <string name="int_ior" value="diamond"/>
            <rgb name="specular_transmittance" value="0.7, 0.9, 1.0"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" value="0.55, 0.1, 0.1"/>
        <float name="radius" value="0.2"/>
        <bsdf type="dielectric">
            <float name="int_ior" value="1.2"/>
            <float name="ext_ior" value="1.6"/>
            <rgb name="specular_reflectance" value="1.0, 0.6, 0.6"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.3"/>
            <rotate y="1" angle="30"/>
            <translate value="0, 0.45, 0.6"/>
        </transform>
        <bsdf type="thindielectric">
            <string name="int_ior" value="bk7"/>
            <rgb name="specular_transmittance" value="1.0, 0.9, 0.7"/>
        </bsdf>
    </shape>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>
</scene>
