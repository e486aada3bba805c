<?xml version="1.0" encoding="UTF-8"?>
<MRML>
ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ  <VolumeProperty name="CT-·šed" shade="1" ambient="0.1" diffuse="0.9" specular="0.2" specularPower="10" interpolation="1" gradientOpaname="Step" scalarOpacity="8 0 1 10 0 10 1 20 1" colorTransfer="8 0 1 0 0 20 0 0 1"/>
</MRML>
