<?xml version="1.0" encoding="UTF-8"?>
<!-- The glTF 2.0 MIME types (IANA: model/gltf+json, model/gltf-binary), for systems whose
     shared-mime-info does not know them yet. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="model/gltf+json">
    <comment>glTF 2.0 model</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.gltf"/>
  </mime-type>
  <mime-type type="model/gltf-binary">
    <comment>glTF 2.0 binary model</comment>
    <magic priority="60">
      <match type="string" value="glTF" offset="0"/>
    </magic>
    <glob pattern="*.glb"/>
  </mime-type>
</mime-info>
