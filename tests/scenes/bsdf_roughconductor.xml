<?xml version="1.0" encoding="utf-8"?>
<!-- Rough conductors: a GGX copper sphere (a material name), a Beckmann sphere with eta and k and a tint, a
brushed aluminium (anisotropic GGX) panel on the back wall and an anisotropic Beckmann panel of material
"none" tilted towards the light, sampling the whole distribution. The panels are rectangles turned about x only, where our shading
frame's tangent is Mitsuba's dp/du, so alpha_u and alpha_v lie along the same axes in both renderers.
Compared with Mitsuba 3 by scripts/compare-mitsuba (tests/scenes/README.md). -->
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

    <!-- GGX, alpha 0.15, copper -->
    <shape type="sphere">
        <point name="center" value="-0.45, 0.25, -0.3"/>
        <float name="radius" value="0.25"/>
        <bsdf type="roughconductor">
            <string name="distribution" value="ggx"/>
            <float name="alpha" value="0.15"/>
            <string name="material" value="Cu"/>
        </bsdf>
    </shape>
    <!-- Beckmann (the default), alpha 0.3, a gold-like eta and k with a tint -->
    <shape type="sphere">
        <point name="center" value="0.45, 0.25, -0.2"/>
        <float name="radius" value="0.25"/>
        <bsdf type="roughconductor">
            <float name="alpha" value="0.3"/>
            <rgb name="eta" value="0.2, 0.45, 1.4"/>
            <rgb name="k" value="3.9, 2.4, 1.6"/>
            <rgb name="specular_reflectance" value="0.9, 0.9, 0.8"/>
        </bsdf>
    </shape>
    <!-- brushed aluminium panel on the back wall: GGX, alpha_u 0.05 (along x), alpha_v 0.4 -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.4" y="0.2"/>
            <translate value="0, 0.55, -0.98"/>
        </transform>
        <bsdf type="roughconductor">
            <string name="distribution" value="ggx"/>
            <float name="alpha_u" value="0.05"/>
            <float name="alpha_v" value="0.4"/>
            <string name="material" value="Al"/>
        </bsdf>
    </shape>
    <!-- panel tilted towards the light: Beckmann, alpha_u 0.4, alpha_v 0.08, material none (the default), the
         whole distribution sampled -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.22" y="0.14"/>
            <rotate x="1" angle="-55"/>
            <translate value="0, -0.5, 0.6"/>
        </transform>
        <bsdf type="roughconductor">
            <string name="distribution" value="beckmann"/>
            <float name="alpha_u" value="0.4"/>
            <float name="alpha_v" value="0.08"/>
            <boolean name="sample_visible" value="false"/>
        </bsdf>
    </shape>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>
</scene>
