// An empty program: its build links one layer whole (src/CMakeLists.txt), so that a call from
// the layer into a layer above it fails to link.
int main() {
  return 0;
}
