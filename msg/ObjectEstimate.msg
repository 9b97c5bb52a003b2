# The pre-sensed object (paper Sec. III-A): its 9D box, its physical prior and Eq. (3).
# header.frame_id: the frame of `pose` (camera_color_optical_frame as measured).
Header header
bool found                      # false: nothing matched; `reason` says why, the rest is unset
string reason
string prompt                   # the text prompt that selected it
string label                    # the grounded description (e.g. "red cylinder")
float32 confidence              # grounding confidence [0, 1]
string answered_by              # classical | mask_server: which segmentation answered
geometry_msgs/Pose pose         # box centre and axes (O_O before adaptation) [m]
geometry_msgs/Vector3 size      # box extents l, w, h along its x, y, z axes [m]
string shape                    # box | cylinder | sphere
float64 density_kg_m3           # rho~ [kg/m^3]
float64 beta                    # volume factor [-]
float64[3] alpha                # MoI factors [-]
string prior_source             # knowledge_base | vlm | ...
string[] warnings               # what this answer fell back on: an RGB-D pair older than the request, the local knowledge base for the prior service
float64 mass_kg                 # m~_o, Eq. (3a) [kg]
float64 mass_stddev_kg          # 1-sigma of m~_o from the density range [kg]
float64[9] inertia_kg_m2        # J~_o about O_O in box axes, row-major, Eq. (3b) [kg m^2]
string[] alternatives           # other candidate labels for an ambiguous prompt
float32[] alternative_confidences
