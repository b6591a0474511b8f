# Documents and exports: sketch/1 and session/1 JSON, OBJ/PLY/STL/glb. The only folder that
# includes nlohmann-json, OpenMesh and tinygltf.
inkshape_core_folder(io
  SOURCES src/json_stroke.cpp src/sketch_json.cpp src/session_json.cpp src/openmesh_export.cpp src/scene_export.cpp
  PUBLIC inkshape::core_scene
  PRIVATE nlohmann_json::nlohmann_json OpenMeshCore TinyGLTF::TinyGLTF)
