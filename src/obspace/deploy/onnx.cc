// policy.onnx written as protobuf by hand (the ONNX IR's field numbers, no
// protobuf library), and a reader that evaluates what it wrote, for the
// parity check where onnxruntime is not at hand.
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <stdexcept>

#include "obspace/deploy/deploy.h"
#include "obspace/util/provenance.h"

namespace obspace {
namespace {

// ONNX's protobuf field numbers (onnx.proto, IR version 8).
namespace field {
constexpr int kModelIrVersion = 1, kModelProducerName = 2, kModelProducerVersion = 3, kModelDocString = 6,
              kModelGraph = 7, kModelOpsetImport = 8, kModelMetadataProps = 14;
constexpr int kOpsetDomain = 1, kOpsetVersion = 2;
constexpr int kEntryKey = 1, kEntryValue = 2;
constexpr int kGraphNode = 1, kGraphName = 2, kGraphInitializer = 5, kGraphDocString = 10, kGraphInput = 11,
              kGraphOutput = 12;
constexpr int kNodeInput = 1, kNodeOutput = 2, kNodeName = 3, kNodeOpType = 4, kNodeAttribute = 5;
constexpr int kAttrName = 1, kAttrF = 2, kAttrI = 3, kAttrType = 20;
constexpr int kTensorDims = 1, kTensorDataType = 2, kTensorFloatData = 4, kTensorName = 8, kTensorRawData = 9;
constexpr int kValueName = 1, kValueType = 2;
constexpr int kTypeTensor = 1, kTensorTypeElem = 1, kTensorTypeShape = 2;
constexpr int kShapeDim = 1, kDimValue = 1, kDimParam = 2;
}  // namespace field
constexpr int kFloatType = 1;      // TensorProto.FLOAT
constexpr int kAttrFloat = 1, kAttrInt = 2;  // AttributeProto.FLOAT, .INT
constexpr int kIrVersion = 8, kOpset = 17;

// A protobuf message being written.
class Message {
 public:
  void Varint(uint64_t v) {
    while (v >= 0x80) {
      b_.push_back(static_cast<char>((v & 0x7f) | 0x80));
      v >>= 7;
    }
    b_.push_back(static_cast<char>(v));
  }
  void Int(int f, int64_t v) {
    Key(f, 0);
    Varint(static_cast<uint64_t>(v));
  }
  void Float(int f, float v) {
    Key(f, 5);
    char c[4];
    std::memcpy(c, &v, 4);
    b_.append(c, 4);
  }
  void Bytes(int f, std::string_view s) {
    Key(f, 2);
    Varint(s.size());
    b_.append(s);
  }
  void Sub(int f, const Message& m) { Bytes(f, m.b_); }
  const std::string& bytes() const { return b_; }

 private:
  void Key(int f, int wire) { Varint(static_cast<uint64_t>(f) << 3 | static_cast<uint64_t>(wire)); }
  std::string b_;
};

Message Tensor(const std::string& name, const std::vector<int64_t>& dims, const std::vector<float>& v) {
  Message t;
  for (int64_t d : dims) t.Int(field::kTensorDims, d);
  t.Int(field::kTensorDataType, kFloatType);
  t.Bytes(field::kTensorName, name);
  std::string raw(v.size() * 4, '\0');  // little-endian float32 (x86, ARM)
  std::memcpy(raw.data(), v.data(), raw.size());
  t.Bytes(field::kTensorRawData, raw);
  return t;
}

Message ValueInfo(const std::string& name, const std::string& batch, int64_t dim, const std::string& doc) {
  Message d0, d1, shape, tensor, type, v;
  d0.Bytes(field::kDimParam, batch);
  d1.Int(field::kDimValue, dim);
  shape.Sub(field::kShapeDim, d0);
  shape.Sub(field::kShapeDim, d1);
  tensor.Int(field::kTensorTypeElem, kFloatType);
  tensor.Sub(field::kTensorTypeShape, shape);
  type.Sub(field::kTypeTensor, tensor);
  v.Bytes(field::kValueName, name);
  v.Sub(field::kValueType, type);
  v.Bytes(3, doc);  // ValueInfoProto.doc_string
  return v;
}

struct Attr {
  std::string name;
  int64_t i = 0;
  bool is_float = false;
  float f = 0.0f;
};

Message Node(const std::string& op, const std::vector<std::string>& in, const std::string& out,
             const std::vector<Attr>& attrs = {}) {
  Message n;
  for (const std::string& s : in) n.Bytes(field::kNodeInput, s);
  n.Bytes(field::kNodeOutput, out);
  n.Bytes(field::kNodeName, out + "_" + op);
  n.Bytes(field::kNodeOpType, op);
  for (const Attr& a : attrs) {
    Message m;
    m.Bytes(field::kAttrName, a.name);
    if (a.is_float) {
      m.Float(field::kAttrF, a.f);
      m.Int(field::kAttrType, kAttrFloat);
    } else {
      m.Int(field::kAttrI, a.i);
      m.Int(field::kAttrType, kAttrInt);
    }
    n.Sub(field::kNodeAttribute, m);
  }
  return n;
}

// ---- reading ---------------------------------------------------------------
class Reader {
 public:
  explicit Reader(std::string_view b) : b_(b) {}
  bool Done() const { return at_ >= b_.size(); }
  uint64_t Varint() {
    uint64_t v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      if (at_ >= b_.size()) throw std::invalid_argument("ONNX model: truncated varint");
      const uint8_t c = static_cast<uint8_t>(b_[at_++]);
      v |= static_cast<uint64_t>(c & 0x7f) << shift;
      if (!(c & 0x80)) return v;
    }
    throw std::invalid_argument("ONNX model: bad varint");
  }
  // The next field: its number and wire type; the value is read by the caller.
  std::pair<int, int> Key() {
    const uint64_t k = Varint();
    return {static_cast<int>(k >> 3), static_cast<int>(k & 7)};
  }
  std::string_view Bytes() {
    const uint64_t n = Varint();
    if (n > b_.size() - at_) throw std::invalid_argument("ONNX model: truncated field");
    const std::string_view s = b_.substr(at_, n);
    at_ += n;
    return s;
  }
  float Fixed32() {
    if (at_ + 4 > b_.size()) throw std::invalid_argument("ONNX model: truncated float");
    float f;
    std::memcpy(&f, b_.data() + at_, 4);
    at_ += 4;
    return f;
  }
  void Skip(int wire) {
    switch (wire) {
      case 0: Varint(); break;
      case 1: at_ += 8; break;
      case 2: Bytes(); break;
      case 5: at_ += 4; break;
      default: throw std::invalid_argument(fmt::format("ONNX model: wire type {} not read", wire));
    }
  }

 private:
  std::string_view b_;
  size_t at_ = 0;
};

struct ReadTensor {
  std::vector<int64_t> dims;
  std::vector<float> v;
};
struct ReadNode {
  std::string op, out;
  std::vector<std::string> in;
  std::map<std::string, int64_t> ints;
  std::map<std::string, float> floats;
};
struct ReadGraph {
  std::vector<ReadNode> nodes;
  std::map<std::string, ReadTensor> init;
  std::vector<std::string> inputs, outputs;
};

std::string ValueName(std::string_view b) {
  Reader r(b);
  while (!r.Done()) {
    const auto [f, w] = r.Key();
    if (f == field::kValueName && w == 2) return std::string(r.Bytes());
    r.Skip(w);
  }
  return "";
}

ReadGraph ParseGraph(std::string_view b) {
  ReadGraph g;
  Reader r(b);
  while (!r.Done()) {
    const auto [f, w] = r.Key();
    if (w != 2) {
      r.Skip(w);
      continue;
    }
    const std::string_view sub = r.Bytes();
    if (f == field::kGraphNode) {
      ReadNode n;
      Reader nr(sub);
      while (!nr.Done()) {
        const auto [nf, nw] = nr.Key();
        if (nw != 2) {
          nr.Skip(nw);
          continue;
        }
        const std::string_view v = nr.Bytes();
        if (nf == field::kNodeInput) n.in.emplace_back(v);
        else if (nf == field::kNodeOutput) n.out = std::string(v);
        else if (nf == field::kNodeOpType) n.op = std::string(v);
        else if (nf == field::kNodeAttribute) {
          Reader ar(v);
          std::string name;
          int64_t i = 0;
          float fl = 0.0f;
          int type = 0;
          while (!ar.Done()) {
            const auto [af, aw] = ar.Key();
            if (af == field::kAttrName && aw == 2) name = std::string(ar.Bytes());
            else if (af == field::kAttrI && aw == 0) i = static_cast<int64_t>(ar.Varint());
            else if (af == field::kAttrF && aw == 5) fl = ar.Fixed32();
            else if (af == field::kAttrType && aw == 0) type = static_cast<int>(ar.Varint());
            else ar.Skip(aw);
          }
          if (type == kAttrFloat) n.floats[name] = fl;
          else n.ints[name] = i;
        }
      }
      g.nodes.push_back(std::move(n));
    } else if (f == field::kGraphInitializer) {
      ReadTensor t;
      std::string name;
      Reader tr(sub);
      while (!tr.Done()) {
        const auto [tf, tw] = tr.Key();
        if (tf == field::kTensorDims && tw == 0) {
          t.dims.push_back(static_cast<int64_t>(tr.Varint()));
        } else if (tf == field::kTensorDataType && tw == 0) {
          if (tr.Varint() != kFloatType) throw std::invalid_argument("ONNX model: an initializer is not float32");
        } else if (tf == field::kTensorName && tw == 2) {
          name = std::string(tr.Bytes());
        } else if (tf == field::kTensorRawData && tw == 2) {
          const std::string_view raw = tr.Bytes();
          t.v.resize(raw.size() / 4);
          std::memcpy(t.v.data(), raw.data(), t.v.size() * 4);
        } else if (tf == field::kTensorFloatData && tw == 2) {
          Reader fr(tr.Bytes());
          while (!fr.Done()) t.v.push_back(fr.Fixed32());
        } else {
          tr.Skip(tw);
        }
      }
      g.init[name] = std::move(t);
    } else if (f == field::kGraphInput) {
      g.inputs.push_back(ValueName(sub));
    } else if (f == field::kGraphOutput) {
      g.outputs.push_back(ValueName(sub));
    }
  }
  return g;
}

std::string_view GraphBytes(const std::string& model, std::vector<std::pair<std::string, std::string>>* meta) {
  Reader r(model);
  std::string_view graph;
  while (!r.Done()) {
    const auto [f, w] = r.Key();
    if (f == field::kModelGraph && w == 2) {
      graph = r.Bytes();
    } else if (f == field::kModelMetadataProps && w == 2) {
      Reader e(r.Bytes());
      std::string k, v;
      while (!e.Done()) {
        const auto [ef, ew] = e.Key();
        if (ef == field::kEntryKey && ew == 2) k = std::string(e.Bytes());
        else if (ef == field::kEntryValue && ew == 2) v = std::string(e.Bytes());
        else e.Skip(ew);
      }
      if (meta) meta->emplace_back(k, v);
    } else {
      r.Skip(w);
    }
  }
  return graph;
}

// A value during evaluation: rows x cols, row-major (an initializer of one
// dimension is 1 x n and broadcasts over rows).
struct Value {
  int rows = 0, cols = 0;
  std::vector<float> v;
};

}  // namespace

std::string OnnxModel(const DeployedPolicy& p) {
  const ActorNetwork& net = p.network();
  Message graph;
  graph.Bytes(field::kGraphName, "obspace_policy");
  graph.Bytes(field::kGraphDocString, "obspace SAC actor: deterministic action (mean, tanh, scaled to ctrlrange)");
  std::string x = "obs";
  if (p.has_preprocessing()) {
    // Each channel's clip, then its scale (a channel's options), as training applied them.
    graph.Sub(field::kGraphInitializer, Tensor("clip_lo", {p.obs_dim()}, p.clip_lo()));
    graph.Sub(field::kGraphInitializer, Tensor("clip_hi", {p.obs_dim()}, p.clip_hi()));
    graph.Sub(field::kGraphInitializer, Tensor("obs_scale", {p.obs_dim()}, p.scale()));
    graph.Sub(field::kGraphNode, Node("Max", {x, "clip_lo"}, "obs_above"));
    graph.Sub(field::kGraphNode, Node("Min", {"obs_above", "clip_hi"}, "obs_clipped"));
    graph.Sub(field::kGraphNode, Node("Mul", {"obs_clipped", "obs_scale"}, "obs_scaled"));
    x = "obs_scaled";
  }
  auto dense = [&](const DenseLayer& l, const std::string& name, const std::string& out) {
    graph.Sub(field::kGraphInitializer, Tensor(name + ".weight", {l.out, l.in}, l.weight));
    graph.Sub(field::kGraphInitializer, Tensor(name + ".bias", {l.out}, l.bias));
    graph.Sub(field::kGraphNode, Node("Gemm", {x, name + ".weight", name + ".bias"}, out, {{"transB", 1}}));
  };
  for (size_t l = 0; l < net.hidden.size(); ++l) {
    const std::string name = fmt::format("fc{}", l);
    dense(net.hidden[l], name, name + "_pre");
    graph.Sub(field::kGraphNode, Node("Relu", {name + "_pre"}, name + "_out"));
    x = name + "_out";
  }
  dense(net.mean, "mu", "mu_out");
  graph.Sub(field::kGraphNode, Node("Tanh", {"mu_out"}, "squashed"));
  graph.Sub(field::kGraphInitializer, Tensor("action_half", {p.act_dim()}, p.action_half()));
  graph.Sub(field::kGraphInitializer, Tensor("action_mid", {p.act_dim()}, p.action_mid()));
  graph.Sub(field::kGraphNode, Node("Mul", {"squashed", "action_half"}, "action_centred"));
  graph.Sub(field::kGraphNode, Node("Add", {"action_centred", "action_mid"}, "actions"));
  graph.Sub(field::kGraphInput, ValueInfo("obs", "batch", p.obs_dim(), "the sensors in layout order (layout.json)"));
  graph.Sub(field::kGraphOutput, ValueInfo("actions", "batch", p.act_dim(), "ctrl of each actuator, its own units"));

  Message model;
  model.Int(field::kModelIrVersion, kIrVersion);
  Message opset;
  opset.Bytes(field::kOpsetDomain, "");
  opset.Int(field::kOpsetVersion, kOpset);
  model.Sub(field::kModelOpsetImport, opset);
  model.Bytes(field::kModelProducerName, "obspace");
  model.Bytes(field::kModelProducerVersion, CurrentProvenance().obspace);
  model.Bytes(field::kModelDocString, fmt::format("policy of {} on task {}, space {}", p.origin(), p.config().task,
                                                  p.space()->spec().ToString()));
  model.Sub(field::kModelGraph, graph);
  std::vector<std::string> labels;
  for (const LayoutEntry& e : p.layout()) labels.insert(labels.end(), e.labels.begin(), e.labels.end());
  const std::vector<std::pair<std::string, std::string>> meta = {
      {"obspace.layout", LayoutJson(p)},
      {"task", p.config().task},
      {"observation_space", p.space()->spec().ToString()},
      {"observation_names", fmt::format("{}", fmt::join(labels, ","))},
      {"action_names", fmt::format("{}", fmt::join(p.action_names(), ","))},
      {"control_dt", fmt::format("{}", p.task()->dt())},
      {"history", std::to_string(p.space()->history())},
      {"provenance", p.provenance()},
      {"exported_by", ProvenanceLine(CurrentProvenance())},
  };
  for (const auto& [k, v] : meta) {
    Message e;
    e.Bytes(field::kEntryKey, k);
    e.Bytes(field::kEntryValue, v);
    model.Sub(field::kModelMetadataProps, e);
  }
  return model.bytes();
}

std::vector<std::pair<std::string, std::string>> OnnxMetadata(const std::string& model_bytes) {
  std::vector<std::pair<std::string, std::string>> meta;
  GraphBytes(model_bytes, &meta);
  return meta;
}

std::vector<float> EvaluateOnnx(const std::string& model_bytes, std::span<const float> inputs, int n) {
  const ReadGraph g = ParseGraph(GraphBytes(model_bytes, nullptr));
  if (g.inputs.size() != 1 || g.outputs.size() != 1) {
    throw std::invalid_argument("ONNX model: not one input and one output");
  }
  std::map<std::string, Value> vals;
  for (const auto& [name, t] : g.init) {
    Value v;
    v.rows = t.dims.size() == 2 ? static_cast<int>(t.dims[0]) : 1;
    v.cols = t.dims.size() == 2 ? static_cast<int>(t.dims[1]) : static_cast<int>(t.v.size());
    v.v = t.v;
    vals[name] = std::move(v);
  }
  Value in;
  in.rows = n;
  in.cols = n > 0 ? static_cast<int>(inputs.size()) / n : 0;
  in.v.assign(inputs.begin(), inputs.end());
  vals[g.inputs[0]] = std::move(in);
  auto get = [&](const std::string& name) -> const Value& {
    const auto it = vals.find(name);
    if (it == vals.end()) throw std::invalid_argument("ONNX model: value '" + name + "' used before it is made");
    return it->second;
  };
  for (const ReadNode& node : g.nodes) {
    Value out;
    if (node.op == "Gemm") {
      const Value& a = get(node.in.at(0));
      const Value& w = get(node.in.at(1));
      const Value& c = get(node.in.at(2));
      const bool tb = node.ints.count("transB") && node.ints.at("transB") == 1;
      if (!tb || node.ints.count("transA")) throw std::invalid_argument("ONNX model: Gemm other than A * B^T + C");
      out.rows = a.rows;
      out.cols = w.rows;
      if (w.cols != a.cols) throw std::invalid_argument("ONNX model: Gemm of mismatched sizes");
      out.v.resize(static_cast<size_t>(out.rows) * out.cols);
      for (int r = 0; r < out.rows; ++r) {
        for (int o = 0; o < out.cols; ++o) {
          double s = 0.0;
          for (int i = 0; i < a.cols; ++i) s += static_cast<double>(a.v[static_cast<size_t>(r) * a.cols + i]) *
                                                w.v[static_cast<size_t>(o) * w.cols + i];
          out.v[static_cast<size_t>(r) * out.cols + o] = static_cast<float>(s + c.v[static_cast<size_t>(o)]);
        }
      }
    } else if (node.op == "Relu" || node.op == "Tanh") {
      out = get(node.in.at(0));
      for (float& x : out.v) x = node.op == "Relu" ? (x > 0.0f ? x : 0.0f) : std::tanh(x);
    } else if (node.op == "Add" || node.op == "Mul" || node.op == "Max" || node.op == "Min") {
      out = get(node.in.at(0));
      const Value& b = get(node.in.at(1));
      if (b.rows != 1 || b.cols != out.cols) throw std::invalid_argument("ONNX model: broadcast other than [n] over rows");
      for (int r = 0; r < out.rows; ++r) {
        for (int c = 0; c < out.cols; ++c) {
          float& x = out.v[static_cast<size_t>(r) * out.cols + c];
          const float y = b.v[static_cast<size_t>(c)];
          if (node.op == "Add") x += y;
          else if (node.op == "Mul") x *= y;
          else if (node.op == "Max") x = std::max(x, y);
          else x = std::min(x, y);
        }
      }
    } else {
      throw std::invalid_argument("ONNX model: op '" + node.op + "' is not one obspace writes");
    }
    vals[node.out] = std::move(out);
  }
  return get(g.outputs[0]).v;
}

}  // namespace obspace
