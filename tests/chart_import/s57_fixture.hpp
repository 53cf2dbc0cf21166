#pragma once
// S-57 cells for tests, written by GDAL's own S-57 writer (the driver ogr2ogr -f S57
// uses). That writer takes geometry only as S-57 primitives linked from the features
// (the RETURN_PRIMITIVES / RETURN_LINKAGES form of a cell): so an area here is one
// connected node and one edge around its ring, a point one isolated node, soundings one
// isolated node of 3-D points, the depth in Z.
#include <cpl_string.h>
#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace usv::testing {

struct S57Feature {
  std::string object_class;                      // LNDARE, DEPARE, WRECKS, ...
  std::vector<std::pair<double, double>> where;  // lon, lat: one point, or a ring (not closed)
  std::map<std::string, double> attributes;      // DRVAL1, CATCOV, ...
};

struct S57Sounding {
  double lon, lat, depth_m;
};

// Writes `path` (NAME.000, or NAME.001 with update_number 1 for an update of it).
// `first_rcid` keeps an update's records apart from its base's.
inline void write_s57(const std::string& path, const std::vector<S57Feature>& features,
                      const std::vector<S57Sounding>& soundings = {}, int update_number = 0,
                      int first_rcid = 1) {
  static const std::map<std::string, int> kObjl = {
      {"DEPARE", 42},  {"DRGARE", 46},  {"LNDARE", 71},  {"OBSTRN", 86}, {"SOUNDG", 129},
      {"UWTROC", 153}, {"UNSARE", 154}, {"WRECKS", 159}, {"M_COVR", 302}};
  GDALAllRegister();
  auto* driver = GetGDALDriverManager()->GetDriverByName("S57");
  if (!driver) throw std::runtime_error("this GDAL has no S57 driver");
  char** options = CSLSetNameValue(nullptr, "S57_UPDN", std::to_string(update_number).c_str());
  GDALDataset* ds = driver->Create(path.c_str(), 0, 0, 0, GDT_Unknown, options);
  CSLDestroy(options);
  if (!ds) throw std::runtime_error("GDAL cannot create " + path);
  int rcid = first_rcid;
  auto add = [&](const char* layer_name, OGRFeature& f) {
    if (ds->GetLayerByName(layer_name)->CreateFeature(&f) != OGRERR_NONE) {
      throw std::runtime_error(std::string("GDAL cannot write a ") + layer_name + " to " + path);
    }
  };
  auto link = [](OGRFeature& f, int rcnm, int target, int ornt, int usag, int mask) {
    const int n[] = {rcnm}, id[] = {target}, o[] = {ornt}, u[] = {usag}, m[] = {mask};
    f.SetField("NAME_RCNM", 1, n);
    f.SetField("NAME_RCID", 1, id);
    f.SetField("ORNT", 1, o);
    f.SetField("USAG", 1, u);
    f.SetField("MASK", 1, m);
  };
  auto feature_record = [&](const std::string& cls, int prim, OGRFeature& f) {
    const int id = rcid++;
    f.SetField("RCID", id);
    f.SetField("PRIM", prim);
    f.SetField("GRUP",
               cls == "LNDARE" || cls == "DEPARE" || cls == "DRGARE" || cls == "UNSARE" ? 1 : 2);
    f.SetField("OBJL", kObjl.at(cls));
    f.SetField("AGEN", 540);
    f.SetField("FIDN", id);
    f.SetField("FIDS", 1);
  };
  for (const auto& feature : features) {
    OGRLayer* layer = ds->GetLayerByName(feature.object_class.c_str());
    if (!layer) throw std::runtime_error("GDAL's S-57 writer has no class " + feature.object_class);
    OGRFeature f(layer->GetLayerDefn());
    if (feature.where.size() == 1) {
      OGRFeature node(ds->GetLayerByName("IsolatedNode")->GetLayerDefn());
      const int node_id = rcid++;
      node.SetField("RCNM", 110);
      node.SetField("RCID", node_id);
      node.SetGeometry(
          std::make_unique<OGRPoint>(feature.where[0].first, feature.where[0].second).get());
      add("IsolatedNode", node);
      feature_record(feature.object_class, 1, f);
      link(f, 110, node_id, 255, 255, 255);
    } else {
      // The ring starts and ends at one connected node; the edge holds the vertices between.
      OGRFeature node(ds->GetLayerByName("ConnectedNode")->GetLayerDefn());
      const int node_id = rcid++;
      node.SetField("RCNM", 120);
      node.SetField("RCID", node_id);
      node.SetGeometry(
          std::make_unique<OGRPoint>(feature.where[0].first, feature.where[0].second).get());
      add("ConnectedNode", node);
      OGRFeature edge(ds->GetLayerByName("Edge")->GetLayerDefn());
      const int edge_id = rcid++;
      edge.SetField("RCNM", 130);
      edge.SetField("RCID", edge_id);
      OGRLineString line;
      for (std::size_t i = 1; i < feature.where.size(); ++i)
        line.addPoint(feature.where[i].first, feature.where[i].second);
      edge.SetGeometry(&line);
      for (const char* end : {"0", "1"}) {
        edge.SetField((std::string("NAME_RCNM_") + end).c_str(), 120);
        edge.SetField((std::string("NAME_RCID_") + end).c_str(), node_id);
        edge.SetField((std::string("ORNT_") + end).c_str(), 255);
        edge.SetField((std::string("USAG_") + end).c_str(), 255);
        edge.SetField((std::string("TOPI_") + end).c_str(), end[0] == '0' ? 1 : 2);
        edge.SetField((std::string("MASK_") + end).c_str(), 255);
      }
      add("Edge", edge);
      feature_record(feature.object_class, 3, f);
      link(f, 130, edge_id, 1, 1, 2);
    }
    for (const auto& [name, value] : feature.attributes) f.SetField(name.c_str(), value);
    add(feature.object_class.c_str(), f);
  }
  if (!soundings.empty()) {
    OGRFeature node(ds->GetLayerByName("IsolatedNode")->GetLayerDefn());
    const int node_id = rcid++;
    node.SetField("RCNM", 110);
    node.SetField("RCID", node_id);
    OGRMultiPoint points;
    for (const auto& s : soundings)
      points.addGeometry(std::make_unique<OGRPoint>(s.lon, s.lat, s.depth_m).get());
    node.SetGeometry(&points);
    add("IsolatedNode", node);
    OGRFeature f(ds->GetLayerByName("SOUNDG")->GetLayerDefn());
    feature_record("SOUNDG", 1, f);
    link(f, 110, node_id, 255, 255, 255);
    add("SOUNDG", f);
  }
  GDALClose(ds);
}

}  // namespace usv::testing
