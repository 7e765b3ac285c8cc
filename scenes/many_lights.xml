<?xml version="1.0" encoding="utf-8"?>
<!--
Many lights (issue 35's light tree): a 16 x 16 grid of small emitters over a 10 x 10 floor, alternately
spheres of radius 0.04 and 0.1 x 0.1 squares facing down, 0.7 to 1.45 above it, of powers spread over 1:64
and four colours, with seven boxes among them and a back wall. Written by `scripts/gen-many-lights`.
-->
<scene version="3.0.0">
    <default name="integrator" value="path"/>
    <default name="sampler" value="independent"/>
    <default name="spp" value="64"/>
    <default name="res_x" value="128"/>
    <default name="res_y" value="96"/>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 4, 7.5" target="0, 0.3, -0.5" up="0, 1, 0"/>
        </transform>
        <sampler type="$sampler">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res_x"/>
            <integer name="height" value="$res_y"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="grey">
        <rgb name="reflectance" value="0.6, 0.6, 0.6"/>
    </bsdf>
    <bsdf type="diffuse" id="black">
        <rgb name="reflectance" value="0, 0, 0"/>
    </bsdf>

    <!-- floor (y = 0, facing up) -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="5"/>
            <rotate x="1" angle="-90"/>
        </transform>
        <ref id="grey"/>
    </shape>
    <!-- back wall (z = -5, facing the camera) -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="5"/>
            <translate y="5" z="-5"/>
        </transform>
        <ref id="grey"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="-3.5" y="0.7" z="-3.5"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="2, 1.7, 1.2"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-3.033" y="1.45" z="-3.5"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="2.926, 3.901, 4.876"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-2.567" y="1.2" z="-3.5"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="2.972, 1.486, 1.189"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-2.1" y="0.95" z="-3.5"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="5.072, 7.246, 4.347"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.633" y="0.7" z="-3.5"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="4.416, 3.754, 2.65"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-1.167" y="1.45" z="-3.5"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="6.46, 8.614, 10.77"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.7" y="1.2" z="-3.5"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="6.563, 3.281, 2.625"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-0.2333" y="0.95" z="-3.5"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="11.2, 16, 9.6"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.2333" y="0.7" z="-3.5"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="9.752, 8.289, 5.851"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="0.7" y="1.45" z="-3.5"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="14.27, 19.02, 23.78"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.167" y="1.2" z="-3.5"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="14.49, 7.246, 5.797"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="1.633" y="0.95" z="-3.5"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="24.73, 35.33, 21.2"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.1" y="0.7" z="-3.5"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="21.53, 18.3, 12.92"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="2.567" y="1.45" z="-3.5"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="31.5, 42, 52.5"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="3.033" y="1.2" z="-3.5"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="32, 16, 12.8"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="3.5" y="0.95" z="-3.5"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="54.61, 78.02, 46.81"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-3.5" y="0.95" z="-3.033"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="18.26, 9.129, 7.303"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-3.033" y="0.7" z="-3.033"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="7.79, 11.13, 6.677"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-2.567" y="1.45" z="-3.033"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="27.13, 23.06, 16.28"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-2.1" y="1.2" z="-3.033"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="9.922, 13.23, 16.54"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-1.633" y="0.95" z="-3.033"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="40.32, 20.16, 16.13"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.167" y="0.7" z="-3.033"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="17.2, 24.57, 14.74"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-0.7" y="1.45" z="-3.033"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="59.91, 50.92, 35.95"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.2333" y="1.2" z="-3.033"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="21.91, 29.21, 36.52"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="0.2333" y="0.95" z="-3.033"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="89.03, 44.51, 35.61"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.7" y="0.7" z="-3.033"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="37.98, 54.26, 32.56"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="1.167" y="1.45" z="-3.033"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="132.3, 112.5, 79.38"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.633" y="1.2" z="-3.033"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="48.38, 64.51, 80.63"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="2.1" y="0.95" z="-3.033"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="196.6, 98.3, 78.64"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.567" y="0.7" z="-3.033"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="83.88, 119.8, 71.89"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="3.033" y="1.45" z="-3.033"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="4.273, 3.632, 2.564"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="3.5" y="1.2" z="-3.033"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="1.563, 2.084, 2.604"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-3.5" y="1.2" z="-2.567"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="41.67, 35.42, 25"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-3.033" y="0.95" z="-2.567"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="60.96, 81.27, 101.6"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-2.567" y="0.7" z="-2.567"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="61.92, 30.96, 24.77"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-2.1" y="1.45" z="-2.567"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="105.7, 151, 90.58"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.633" y="1.2" z="-2.567"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="92.02, 78.21, 55.21"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-1.167" y="0.95" z="-2.567"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="134.6, 179.5, 224.3"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.7" y="0.7" z="-2.567"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="2, 1, 0.8"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-0.2333" y="1.45" z="-2.567"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="3.413, 4.876, 2.926"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.2333" y="1.2" z="-2.567"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="2.972, 2.526, 1.783"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="0.7" y="0.95" z="-2.567"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="4.347, 5.797, 7.246"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.167" y="0.7" z="-2.567"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="4.416, 2.208, 1.767"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="1.633" y="1.45" z="-2.567"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="7.537, 10.77, 6.46"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.1" y="1.2" z="-2.567"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="6.563, 5.578, 3.938"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="2.567" y="0.95" z="-2.567"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="9.6, 12.8, 16"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="3.033" y="0.7" z="-2.567"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="9.752, 4.876, 3.901"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="3.5" y="1.45" z="-2.567"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="16.64, 23.78, 14.27"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-3.5" y="1.45" z="-2.1"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="5.564, 2.782, 2.226"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-3.033" y="1.2" z="-2.1"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="2.374, 3.391, 2.035"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-2.567" y="0.95" z="-2.1"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="8.268, 7.028, 4.961"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-2.1" y="0.7" z="-2.1"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="3.024, 4.032, 5.04"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-1.633" y="1.45" z="-2.1"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="12.29, 6.143, 4.915"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.167" y="1.2" z="-2.1"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="5.242, 7.489, 4.493"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-0.7" y="0.95" z="-2.1"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="18.26, 15.52, 10.95"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.2333" y="0.7" z="-2.1"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="6.677, 8.903, 11.13"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="0.2333" y="1.45" z="-2.1"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="27.13, 13.57, 10.85"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.7" y="1.2" z="-2.1"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="11.58, 16.54, 9.922"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="1.167" y="0.95" z="-2.1"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="40.32, 34.27, 24.19"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.633" y="0.7" z="-2.1"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="14.74, 19.66, 24.57"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="2.1" y="1.45" z="-2.1"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="59.91, 29.96, 23.96"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.567" y="1.2" z="-2.1"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="25.56, 36.52, 21.91"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="3.033" y="0.95" z="-2.1"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="89.03, 75.67, 53.42"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="3.5" y="0.7" z="-2.1"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="32.56, 43.41, 54.26"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-3.5" y="0.7" z="-1.633"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="12.7, 10.79, 7.62"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-3.033" y="1.45" z="-1.633"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="18.58, 24.77, 30.96"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-2.567" y="1.2" z="-1.633"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="18.87, 9.435, 7.548"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-2.1" y="0.95" z="-1.633"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="32.21, 46.01, 27.6"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.633" y="0.7" z="-1.633"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="28.04, 23.84, 16.83"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-1.167" y="1.45" z="-1.633"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="41.02, 54.69, 68.37"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.7" y="1.2" z="-1.633"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="41.67, 20.84, 16.67"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-0.2333" y="0.95" z="-1.633"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="71.12, 101.6, 60.96"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.2333" y="0.7" z="-1.633"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="61.92, 52.63, 37.15"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="0.7" y="1.45" z="-1.633"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="90.58, 120.8, 151"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.167" y="1.2" z="-1.633"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="92.02, 46.01, 36.81"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="1.633" y="0.95" z="-1.633"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="157, 224.3, 134.6"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.1" y="0.7" z="-1.633"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="2, 1.7, 1.2"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="2.567" y="1.45" z="-1.633"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="2.926, 3.901, 4.876"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="3.033" y="1.2" z="-1.633"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="2.972, 1.486, 1.189"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="3.5" y="0.95" z="-1.633"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="5.072, 7.246, 4.347"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-3.5" y="0.95" z="-1.167"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="115.9, 57.97, 46.37"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-3.033" y="0.7" z="-1.167"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="49.46, 70.66, 42.4"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-2.567" y="1.45" z="-1.167"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="172.3, 146.4, 103.4"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-2.1" y="1.2" z="-1.167"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="63, 84, 105"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-1.633" y="0.95" z="-1.167"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="256, 128, 102.4"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.167" y="0.7" z="-1.167"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="1.598, 2.282, 1.369"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-0.7" y="1.45" z="-1.167"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="5.564, 4.73, 3.339"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.2333" y="1.2" z="-1.167"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="2.035, 2.713, 3.391"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="0.2333" y="0.95" z="-1.167"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="8.268, 4.134, 3.307"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.7" y="0.7" z="-1.167"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="3.528, 5.04, 3.024"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="1.167" y="1.45" z="-1.167"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="12.29, 10.44, 7.372"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.633" y="1.2" z="-1.167"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="4.493, 5.991, 7.489"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="2.1" y="0.95" z="-1.167"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="18.26, 9.129, 7.303"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.567" y="0.7" z="-1.167"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="7.79, 11.13, 6.677"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="3.033" y="1.45" z="-1.167"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="27.13, 23.06, 16.28"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="3.5" y="1.2" z="-1.167"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="9.922, 13.23, 16.54"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-3.5" y="1.2" z="-0.7"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="3.87, 3.29, 2.322"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-3.033" y="0.95" z="-0.7"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="5.661, 7.548, 9.435"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-2.567" y="0.7" z="-0.7"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="5.751, 2.875, 2.3"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-2.1" y="1.45" z="-0.7"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="9.815, 14.02, 8.413"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.633" y="1.2" z="-0.7"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="8.546, 7.264, 5.128"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-1.167" y="0.95" z="-0.7"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="12.5, 16.67, 20.84"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.7" y="0.7" z="-0.7"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="12.7, 6.35, 5.08"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-0.2333" y="1.45" z="-0.7"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="21.67, 30.96, 18.58"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.2333" y="1.2" z="-0.7"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="18.87, 16.04, 11.32"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="0.7" y="0.95" z="-0.7"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="27.6, 36.81, 46.01"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.167" y="0.7" z="-0.7"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="28.04, 14.02, 11.22"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="1.633" y="1.45" z="-0.7"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="47.86, 68.37, 41.02"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.1" y="1.2" z="-0.7"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="41.67, 35.42, 25"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="2.567" y="0.95" z="-0.7"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="60.96, 81.27, 101.6"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="3.033" y="0.7" z="-0.7"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="61.92, 30.96, 24.77"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="3.5" y="1.45" z="-0.7"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="105.7, 151, 90.58"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-3.5" y="1.45" z="-0.2333"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="35.33, 17.67, 14.13"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-3.033" y="1.2" z="-0.2333"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="15.07, 21.53, 12.92"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-2.567" y="0.95" z="-0.2333"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="52.5, 44.63, 31.5"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-2.1" y="0.7" z="-0.2333"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="19.2, 25.6, 32"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-1.633" y="1.45" z="-0.2333"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="78.02, 39.01, 31.21"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.167" y="1.2" z="-0.2333"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="33.29, 47.55, 28.53"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-0.7" y="0.95" z="-0.2333"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="115.9, 98.54, 69.56"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.2333" y="0.7" z="-0.2333"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="42.4, 56.53, 70.66"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="0.2333" y="1.45" z="-0.2333"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="172.3, 86.14, 68.91"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.7" y="1.2" z="-0.2333"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="73.5, 105, 63"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="1.167" y="0.95" z="-0.2333"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="256, 217.6, 153.6"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.633" y="0.7" z="-0.2333"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="1.369, 1.826, 2.282"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="2.1" y="1.45" z="-0.2333"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="5.564, 2.782, 2.226"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.567" y="1.2" z="-0.2333"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="2.374, 3.391, 2.035"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="3.033" y="0.95" z="-0.2333"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="8.268, 7.028, 4.961"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="3.5" y="0.7" z="-0.2333"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="3.024, 4.032, 5.04"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-3.5" y="0.7" z="0.2333"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="80.63, 68.54, 48.38"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-3.033" y="1.45" z="0.2333"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="118, 157.3, 196.6"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-2.567" y="1.2" z="0.2333"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="119.8, 59.91, 47.93"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-2.1" y="0.95" z="0.2333"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="2.991, 4.273, 2.564"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.633" y="0.7" z="0.2333"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="2.604, 2.214, 1.563"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-1.167" y="1.45" z="0.2333"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="3.81, 5.08, 6.35"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.7" y="1.2" z="0.2333"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="3.87, 1.935, 1.548"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-0.2333" y="0.95" z="0.2333"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="6.605, 9.435, 5.661"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.2333" y="0.7" z="0.2333"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="5.751, 4.888, 3.451"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="0.7" y="1.45" z="0.2333"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="8.413, 11.22, 14.02"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.167" y="1.2" z="0.2333"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="8.546, 4.273, 3.418"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="1.633" y="0.95" z="0.2333"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="14.58, 20.84, 12.5"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.1" y="0.7" z="0.2333"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="12.7, 10.79, 7.62"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="2.567" y="1.45" z="0.2333"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="18.58, 24.77, 30.96"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="3.033" y="1.2" z="0.2333"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="18.87, 9.435, 7.548"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="3.5" y="0.95" z="0.2333"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="32.21, 46.01, 27.6"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-3.5" y="0.95" z="0.7"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="10.77, 5.384, 4.307"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-3.033" y="0.7" z="0.7"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="4.594, 6.563, 3.938"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-2.567" y="1.45" z="0.7"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="16, 13.6, 9.6"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-2.1" y="1.2" z="0.7"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="5.851, 7.802, 9.752"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-1.633" y="0.95" z="0.7"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="23.78, 11.89, 9.51"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.167" y="0.7" z="0.7"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="10.14, 14.49, 8.695"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-0.7" y="1.45" z="0.7"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="35.33, 30.03, 21.2"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.2333" y="1.2" z="0.7"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="12.92, 17.23, 21.53"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="0.2333" y="0.95" z="0.7"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="52.5, 26.25, 21"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.7" y="0.7" z="0.7"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="22.4, 32, 19.2"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="1.167" y="1.45" z="0.7"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="78.02, 66.31, 46.81"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.633" y="1.2" z="0.7"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="28.53, 38.04, 47.55"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="2.1" y="0.95" z="0.7"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="115.9, 57.97, 46.37"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.567" y="0.7" z="0.7"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="49.46, 70.66, 42.4"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="3.033" y="1.45" z="0.7"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="172.3, 146.4, 103.4"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="3.5" y="1.2" z="0.7"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="63, 84, 105"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-3.5" y="1.2" z="1.167"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="24.57, 20.89, 14.74"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-3.033" y="0.95" z="1.167"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="35.95, 47.93, 59.91"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-2.567" y="0.7" z="1.167"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="36.52, 18.26, 14.61"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-2.1" y="1.45" z="1.167"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="62.32, 89.03, 53.42"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.633" y="1.2" z="1.167"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="54.26, 46.12, 32.56"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-1.167" y="0.95" z="1.167"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="79.38, 105.8, 132.3"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.7" y="0.7" z="1.167"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="80.63, 40.32, 32.25"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-0.2333" y="1.45" z="1.167"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="137.6, 196.6, 118"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.2333" y="1.2" z="1.167"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="119.8, 101.8, 71.89"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="0.7" y="0.95" z="1.167"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="2.564, 3.418, 4.273"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.167" y="0.7" z="1.167"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="2.604, 1.302, 1.042"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="1.633" y="1.45" z="1.167"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="4.445, 6.35, 3.81"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.1" y="1.2" z="1.167"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="3.87, 3.29, 2.322"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="2.567" y="0.95" z="1.167"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="5.661, 7.548, 9.435"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="3.033" y="0.7" z="1.167"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="5.751, 2.875, 2.3"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="3.5" y="1.45" z="1.167"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="9.815, 14.02, 8.413"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-3.5" y="1.45" z="1.633"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="224.3, 112.2, 89.73"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-3.033" y="1.2" z="1.633"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="1.4, 2, 1.2"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-2.567" y="0.95" z="1.633"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="4.876, 4.145, 2.926"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-2.1" y="0.7" z="1.633"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="1.783, 2.378, 2.972"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-1.633" y="1.45" z="1.633"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="7.246, 3.623, 2.898"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.167" y="1.2" z="1.633"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="3.091, 4.416, 2.65"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-0.7" y="0.95" z="1.633"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="10.77, 9.152, 6.46"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.2333" y="0.7" z="1.633"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="3.938, 5.25, 6.563"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="0.2333" y="1.45" z="1.633"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="16, 8, 6.4"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.7" y="1.2" z="1.633"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="6.826, 9.752, 5.851"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="1.167" y="0.95" z="1.633"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="23.78, 20.21, 14.27"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.633" y="0.7" z="1.633"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="8.695, 11.59, 14.49"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="2.1" y="1.45" z="1.633"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="35.33, 17.67, 14.13"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.567" y="1.2" z="1.633"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="15.07, 21.53, 12.92"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="3.033" y="0.95" z="1.633"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="52.5, 44.63, 31.5"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="3.5" y="0.7" z="1.633"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="19.2, 25.6, 32"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-3.5" y="0.7" z="2.1"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="7.489, 6.366, 4.493"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-3.033" y="1.45" z="2.1"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="10.95, 14.61, 18.26"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-2.567" y="1.2" z="2.1"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="11.13, 5.564, 4.451"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-2.1" y="0.95" z="2.1"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="18.99, 27.13, 16.28"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.633" y="0.7" z="2.1"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="16.54, 14.06, 9.922"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-1.167" y="1.45" z="2.1"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="24.19, 32.25, 40.32"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.7" y="1.2" z="2.1"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="24.57, 12.29, 9.83"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-0.2333" y="0.95" z="2.1"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="41.94, 59.91, 35.95"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.2333" y="0.7" z="2.1"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="36.52, 31.04, 21.91"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="0.7" y="1.45" z="2.1"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="53.42, 71.22, 89.03"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.167" y="1.2" z="2.1"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="54.26, 27.13, 21.71"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="1.633" y="0.95" z="2.1"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="92.61, 132.3, 79.38"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.1" y="0.7" z="2.1"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="80.63, 68.54, 48.38"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="2.567" y="1.45" z="2.1"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="118, 157.3, 196.6"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="3.033" y="1.2" z="2.1"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="119.8, 59.91, 47.93"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="3.5" y="0.95" z="2.1"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="2.991, 4.273, 2.564"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-3.5" y="0.95" z="2.567"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="68.37, 34.18, 27.35"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-3.033" y="0.7" z="2.567"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="29.17, 41.67, 25"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-2.567" y="1.45" z="2.567"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="101.6, 86.35, 60.96"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-2.1" y="1.2" z="2.567"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="37.15, 49.54, 61.92"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-1.633" y="0.95" z="2.567"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="151, 75.48, 60.39"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.167" y="0.7" z="2.567"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="64.41, 92.02, 55.21"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-0.7" y="1.45" z="2.567"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="224.3, 190.7, 134.6"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.2333" y="1.2" z="2.567"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="1.2, 1.6, 2"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="0.2333" y="0.95" z="2.567"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="4.876, 2.438, 1.95"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.7" y="0.7" z="2.567"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="2.08, 2.972, 1.783"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="1.167" y="1.45" z="2.567"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="7.246, 6.159, 4.347"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.633" y="1.2" z="2.567"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="2.65, 3.533, 4.416"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="2.1" y="0.95" z="2.567"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="10.77, 5.384, 4.307"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.567" y="0.7" z="2.567"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="4.594, 6.563, 3.938"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="3.033" y="1.45" z="2.567"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="16, 13.6, 9.6"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="3.5" y="1.2" z="2.567"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="5.851, 7.802, 9.752"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-3.5" y="1.2" z="3.033"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="2.282, 1.94, 1.369"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-3.033" y="0.95" z="3.033"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="3.339, 4.451, 5.564"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-2.567" y="0.7" z="3.033"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="3.391, 1.696, 1.357"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-2.1" y="1.45" z="3.033"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="5.788, 8.268, 4.961"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.633" y="1.2" z="3.033"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="5.04, 4.284, 3.024"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-1.167" y="0.95" z="3.033"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="7.372, 9.83, 12.29"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.7" y="0.7" z="3.033"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="7.489, 3.744, 2.996"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-0.2333" y="1.45" z="3.033"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="12.78, 18.26, 10.95"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.2333" y="1.2" z="3.033"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="11.13, 9.459, 6.677"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="0.7" y="0.95" z="3.033"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="16.28, 21.71, 27.13"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.167" y="0.7" z="3.033"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="16.54, 8.268, 6.615"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="1.633" y="1.45" z="3.033"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="28.22, 40.32, 24.19"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.1" y="1.2" z="3.033"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="24.57, 20.89, 14.74"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="2.567" y="0.95" z="3.033"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="35.95, 47.93, 59.91"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="3.033" y="0.7" z="3.033"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="36.52, 18.26, 14.61"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="3.5" y="1.45" z="3.033"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="62.32, 89.03, 53.42"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-3.5" y="1.45" z="3.5"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="20.84, 10.42, 8.334"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-3.033" y="1.2" z="3.5"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="8.889, 12.7, 7.62"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-2.567" y="0.95" z="3.5"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="30.96, 26.32, 18.58"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-2.1" y="0.7" z="3.5"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="11.32, 15.1, 18.87"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-1.633" y="1.45" z="3.5"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="46.01, 23, 18.4"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.167" y="1.2" z="3.5"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="19.63, 28.04, 16.83"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="-0.7" y="0.95" z="3.5"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="68.37, 58.11, 41.02"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.2333" y="0.7" z="3.5"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="25, 33.34, 41.67"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="0.2333" y="1.45" z="3.5"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="101.6, 50.8, 40.64"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.7" y="1.2" z="3.5"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="43.35, 61.92, 37.15"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="1.167" y="0.95" z="3.5"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="151, 128.3, 90.58"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.633" y="0.7" z="3.5"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="55.21, 73.61, 92.02"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="2.1" y="1.45" z="3.5"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="224.3, 112.2, 89.73"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.567" y="1.2" z="3.5"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="1.4, 2, 1.2"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.05"/>
            <rotate x="1" angle="90"/>
            <translate x="3.033" y="0.95" z="3.5"/>
        </transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="4.876, 4.145, 2.926"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="3.5" y="0.7" z="3.5"/>
        <float name="radius" value="0.04"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="1.783, 2.378, 2.972"/></emitter>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale x="0.25" y="0.3" z="0.25"/>
            <rotate y="1" angle="0"/>
            <translate x="1.2" y="0.3" z="0"/>
        </transform>
        <ref id="grey"/>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale x="0.25" y="0.45" z="0.25"/>
            <rotate y="1" angle="87.43"/>
            <translate x="1.559" y="0.45" z="1.955"/>
        </transform>
        <ref id="grey"/>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale x="0.25" y="0.6" z="0.25"/>
            <rotate y="1" angle="174.9"/>
            <translate x="-0.267" y="0.6" z="1.17"/>
        </transform>
        <ref id="grey"/>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale x="0.25" y="0.3" z="0.25"/>
            <rotate y="1" angle="262.3"/>
            <translate x="-2.252" y="0.3" z="1.085"/>
        </transform>
        <ref id="grey"/>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale x="0.25" y="0.45" z="0.25"/>
            <rotate y="1" angle="349.7"/>
            <translate x="-1.081" y="0.45" z="-0.5207"/>
        </transform>
        <ref id="grey"/>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale x="0.25" y="0.6" z="0.25"/>
            <rotate y="1" angle="437.1"/>
            <translate x="-0.5563" y="0.6" z="-2.437"/>
        </transform>
        <ref id="grey"/>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale x="0.25" y="0.3" z="0.25"/>
            <rotate y="1" angle="524.6"/>
            <translate x="0.7482" y="0.3" z="-0.9382"/>
        </transform>
        <ref id="grey"/>
    </shape>

    <integrator type="$integrator"/>
</scene>
