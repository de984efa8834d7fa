# joints.bridle: a T-bridle; added through the plugin API alone (this folder is all it takes).
rif_add_plugin(KIND joints NAME bridle SOURCES bridle.cpp)
