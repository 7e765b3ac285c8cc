<bsdf type="diffuse" version="3.0.0">
    <rgb name="reflectance" value="0.5, 0.25, 0.125"/>
</bsdf>
