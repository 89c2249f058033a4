// The fem module: its components land with their issue; the target exists so that the
// layers and the link line are in place from the start.
namespace shrike {
void femModuleAnchor() {}
}  // namespace shrike
