<?xml version="1.0" encoding="utf-8"?>
<!-- Rough conductors: a GGX sphere with a metal's eta and k, a Beckmann sphere with material "none" and a
tint, a brushed (anisotropic GGX) panel on the back wall and an anisotropic Beckmann panel tilted towards
the light, sampling the whole distribution. The panels are rectangles turned about x only, where our shading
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

    <!-- GGX, alpha 0.15, a copper-like metal by its eta and k -->
    <shape type="sphere">
        <point name="center" value="-0.45, 0.25, -0.3"/>
        <float name="radius" value="0.25"/>
        <bsdf type="roughconductor">
            <string name="distribution" value="ggx"/>
            <float name="alpha" value="0.15"/>
            <rgb name="eta" value="0.27, 0.68, 1.22"/>
            <rgb name="k" value="3.61, 2.63, 2.29"/>
        </bsdf>
    </shape>
    <!-- Beckmann (the default), alpha 0.3, material none with a tint -->
    <shape type="sphere">
        <point name="center" value="0.45, 0.25, -0.2"/>
        <float name="radius" value="0.25"/>
        <bsdf type="roughconductor">
            <float name="alpha" value="0.3"/>
            <rgb name="specular_reflectance" value="0.9, 0.8, 0.5"/>
        </bsdf>
    </shape>
    <!-- brushed panel on the back wall: GGX, alpha_u 0.05 (along x), alpha_v 0.4 -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.4" y="0.2"/>
            <translate value="0, 0.55, -0.98"/>
        </transform>
        <bsdf type="roughconductor">
            <string name="distribution" value="ggx"/>
            <float name="alpha_u" value="0.05"/>
            <float name="alpha_v" value="0.4"/>
        </bsdf>
    </shape>
    <!-- panel tilted towards the light: Beckmann, alpha_u 0.4, alpha_v 0.08, the whole distribution sampled -->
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
