# famc::codec: the codec library. std + Eigen + OpenMesh + Draco + tinygltf (with nlohmann-json)
# only; never Qt or VTK (tests/codec_has_no_gui_deps checks it). One folder per concern
# (docs/DESIGN.md, section 2); sources are listed explicitly.
add_library(famc_codec STATIC)
target_sources(famc_codec PRIVATE  # core/
  src/core/animation.cpp src/core/file_util.cpp src/core/limits.cpp src/core/mesh_edges.cpp
  src/core/status.cpp
  src/core/thread_pool.cpp)
target_sources(famc_codec PRIVATE  # bitstream/
  src/bitstream/byte_io.cpp src/bitstream/container.cpp src/bitstream/crc32.cpp
  src/bitstream/stream_format.cpp)
target_sources(famc_codec PRIVATE  # entropy/
  src/entropy/binarization.cpp src/entropy/cabac.cpp)
target_sources(famc_codec PRIVATE  # keyframe/
  src/keyframe/draco_bridge.cpp src/keyframe/keyframe_chunk.cpp src/keyframe/keyframe_decoder.cpp
  src/keyframe/keyframe_encoder.cpp src/keyframe/mesh_leftovers.cpp
  src/keyframe/order_context_coding.cpp
  src/keyframe/order_side_info.cpp)
target_sources(famc_codec PRIVATE  # partition/
  src/partition/cluster_graph.cpp src/partition/cluster_stats.cpp
  src/partition/partition_coder.cpp src/partition/segmentation.cpp
  src/partition/virtual_edges.cpp)
target_sources(famc_codec PRIVATE  # transforms/
  src/transforms/barycentres.cpp src/transforms/cluster_transforms.cpp
  src/transforms/trajectory_coder.cpp)
target_sources(famc_codec PRIVATE  # weights/
  src/weights/skinning_prediction.cpp src/weights/skinning_weights.cpp)
target_sources(famc_codec PRIVATE  # residuals/
  src/residuals/coefficient_coder.cpp src/residuals/ld_coder.cpp src/residuals/ld_layers.cpp
  src/residuals/ld_predictors.cpp src/residuals/lifting.cpp src/residuals/residual_coder.cpp
  src/residuals/residual_segment.cpp src/residuals/time_transform.cpp
  src/residuals/transform_coder.cpp)
target_sources(famc_codec PRIVATE  # pipeline/
  src/pipeline/decoder.cpp src/pipeline/encoder.cpp src/pipeline/encoder_stages.cpp
  src/pipeline/option_table.cpp src/pipeline/option_values.cpp src/pipeline/options.cpp
  src/pipeline/segment_decoder.cpp src/pipeline/stream_parts.cpp
  src/pipeline/vertex_order.cpp)
target_sources(famc_codec PRIVATE  # io/
  src/io/io_folder.cpp src/io/io_mesh_common.cpp src/io/io_obj.cpp src/io/io_off.cpp
  src/io/io_ply.cpp src/io/io_pointcache.cpp src/io/io_read.cpp src/io/io_write.cpp
  src/io/io_wrl.cpp src/io/natural_sort.cpp)
target_sources(famc_codec PRIVATE  # io/, glTF 2.0 through Debian's tinygltf
  src/io/gltf_accessor.cpp src/io/gltf_animation_sampler.cpp src/io/gltf_document.cpp
  src/io/gltf_pose.cpp src/io/gltf_primitive.cpp src/io/gltf_reader.cpp src/io/gltf_writer.cpp
  src/io/tiny_gltf_impl.cpp)
target_sources(famc_codec PRIVATE  # metrics/
  src/metrics/metrics_analysis.cpp src/metrics/metrics_diameter.cpp
  src/metrics/metrics_displacement.cpp src/metrics/metrics_kg.cpp src/metrics/metrics_spatial.cpp
  src/metrics/metrics_temporal.cpp)
target_sources(famc_codec PRIVATE  # rd/
  src/rd/parameter_search.cpp src/rd/parameter_search.h src/rd/rate_control.cpp
  src/rd/rd_curve.cpp src/rd/rd_sweep.cpp)
add_library(famc::codec ALIAS famc_codec)
target_include_directories(famc_codec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(famc_codec PUBLIC Threads::Threads
                                 PRIVATE Eigen3::Eigen OpenMeshCore draco::draco
                                         nlohmann_json::nlohmann_json)
# tinygltf's header only: its implementation is compiled in src/io/tiny_gltf_impl.cpp (without
# stb_image), so Debian's libtinygltf.so is not linked.
target_include_directories(famc_codec SYSTEM PRIVATE
                           $<TARGET_PROPERTY:TinyGLTF::TinyGLTF,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(famc_codec PRIVATE _USE_MATH_DEFINES)
# The encoder and the decoder must compute bit-identical predictions on every build (v1 streams
# decode to exact values): no fused multiply-add contraction, whatever the -march.
target_compile_options(famc_codec PRIVATE -ffp-contract=off)
set_target_properties(famc_codec PROPERTIES POSITION_INDEPENDENT_CODE ON)
famc_target_defaults(famc_codec)
