<?xml version="1.0" encoding="utf-8"?>
<!--
White furnace: a closed sphere of radius 1 with a diffuse BSDF of albedo 0.5 that emits radiance 0.5, seen
by a camera at its centre. The radiance is L = 0.5 + 0.5 L, so L = 1 everywhere: used by the tests.
Mitsuba's sphere normals face outwards and its area lights emit only on the front side, so the sphere uses
flip_normals (normals face the camera inside; a one-sided diffuse BSDF then applies), not twosided.
-->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <default name="integrator" value="path"/>

    <sensor type="perspective">
        <float name="fov" value="90"/>
        <transform name="to_world">
            <lookat origin="0, 0, 0" target="0, 0, -1" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="sphere">
        <float name="radius" value="1"/>
        <boolean name="flip_normals" value="true"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.5, 0.5, 0.5"/>
        </bsdf>
        <emitter type="area">
            <rgb name="radiance" value="0.5, 0.5, 0.5"/>
        </emitter>
    </shape>

    <integrator type="$integrator"/>
</scene>
