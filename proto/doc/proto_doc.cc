// proto-doc: the gRPC API reference in Markdown, from a descriptor set with source info
// (protoc --include_source_info): every method of every service with what its comments
// say (what it does, its errors), then every message and enum with their fields.
//
//   proto-doc gaze_api.desc gaze/v1/gaze.proto > docs/api.md
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <google/protobuf/descriptor.pb.h>

namespace {

using google::protobuf::FileDescriptorProto;

// Comments by their descriptor path ("6.0.2.3": service 0, method 3), as protoc keeps them.
std::map<std::string, std::string> Comments(const FileDescriptorProto& file) {
  std::map<std::string, std::string> comments;
  for (const auto& location : file.source_code_info().location()) {
    std::string path;
    for (const int p : location.path()) path += (path.empty() ? "" : ".") + std::to_string(p);
    std::string text = location.leading_comments() + location.trailing_comments();
    // One paragraph: the comment's lines joined, each trimmed.
    std::istringstream lines(text);
    std::string joined;
    for (std::string line; std::getline(lines, line);) {
      const size_t start = line.find_first_not_of(' ');
      if (start == std::string::npos) continue;
      joined += (joined.empty() ? "" : " ") + line.substr(start);
    }
    if (!joined.empty()) comments[path] = joined;
  }
  return comments;
}

std::string Short(const std::string& type) { return type.substr(type.rfind('.') + 1); }

std::string Cell(std::string text) {
  for (size_t at = 0; (at = text.find('|', at)) != std::string::npos; at += 2) text.replace(at, 1, "\\|");
  return text;
}

std::string FieldType(const google::protobuf::FieldDescriptorProto& f) {
  using F = google::protobuf::FieldDescriptorProto;
  static const std::map<int, std::string> kScalar = {
      {F::TYPE_DOUBLE, "double"}, {F::TYPE_FLOAT, "float"},   {F::TYPE_INT64, "int64"},   {F::TYPE_UINT64, "uint64"},
      {F::TYPE_INT32, "int32"},   {F::TYPE_BOOL, "bool"},     {F::TYPE_STRING, "string"}, {F::TYPE_BYTES, "bytes"},
      {F::TYPE_UINT32, "uint32"}, {F::TYPE_SINT32, "sint32"}, {F::TYPE_SINT64, "sint64"}};
  const auto scalar = kScalar.find(f.type());
  const std::string type = scalar != kScalar.end() ? scalar->second : Short(f.type_name());
  return f.label() == F::LABEL_REPEATED ? "repeated " + type : type;
}

void PrintMessage(const google::protobuf::DescriptorProto& m, const std::string& path, const std::string& prefix,
                  const std::map<std::string, std::string>& comments, std::ostream& out) {
  if (m.options().map_entry()) return;
  out << "### " << prefix << m.name() << "\n\n";
  if (comments.count(path)) out << comments.at(path) << "\n\n";
  if (m.field_size() > 0) {
    out << "| field | type | |\n|---|---|---|\n";
    for (int i = 0; i < m.field_size(); ++i) {
      const std::string field = path + ".2." + std::to_string(i);
      out << "| `" << m.field(i).name() << "` | " << FieldType(m.field(i)) << " | "
          << Cell(comments.count(field) ? comments.at(field) : "") << " |\n";
    }
    out << "\n";
  }
  for (int i = 0; i < m.nested_type_size(); ++i) {
    PrintMessage(m.nested_type(i), path + ".3." + std::to_string(i), prefix + m.name() + ".", comments, out);
  }
}

void PrintEnum(const google::protobuf::EnumDescriptorProto& e, const std::string& path, const std::string& prefix,
               const std::map<std::string, std::string>& comments, std::ostream& out) {
  out << "### enum " << prefix << e.name() << "\n\n";
  if (comments.count(path)) out << comments.at(path) << "\n\n";
  out << "| value | number | |\n|---|---|---|\n";
  for (int i = 0; i < e.value_size(); ++i) {
    const std::string value = path + ".2." + std::to_string(i);
    out << "| `" << e.value(i).name() << "` | " << e.value(i).number() << " | "
        << Cell(comments.count(value) ? comments.at(value) : "") << " |\n";
  }
  out << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: proto-doc DESCRIPTOR_SET FILE.proto > api.md\n";
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  google::protobuf::FileDescriptorSet set;
  if (!in || !set.ParseFromIstream(&in)) {
    std::cerr << "proto-doc: cannot read the descriptor set " << argv[1] << "\n";
    return 1;
  }
  for (const FileDescriptorProto& file : set.file()) {
    if (file.name() != argv[2]) continue;
    const std::map<std::string, std::string> comments = Comments(file);
    std::ostream& out = std::cout;
    out << "# " << file.package() << ": API reference\n\n"
        << "Generated from `proto/" << file.name() << "` by `proto-doc` at build time; do not edit (the\n"
        << "`api_doc_current` test fails when it is stale: copy `build/docs/api.md` here).\n\n";
    if (comments.count("12")) out << comments.at("12") << "\n\n";  // the syntax line's comment: the file's
    for (int s = 0; s < file.service_size(); ++s) {
      const auto& service = file.service(s);
      out << "## service " << service.name() << "\n\n";
      for (int m = 0; m < service.method_size(); ++m) {
        const auto& method = service.method(m);
        const std::string path = "6." + std::to_string(s) + ".2." + std::to_string(m);
        out << "### " << method.name() << "\n\n`" << method.name() << "(" << Short(method.input_type()) << ") returns ("
            << (method.server_streaming() ? "stream " : "") << Short(method.output_type()) << ")`\n\n";
        if (comments.count(path)) out << comments.at(path) << "\n\n";
      }
    }
    out << "## Messages\n\n";
    for (int i = 0; i < file.message_type_size(); ++i) PrintMessage(file.message_type(i), "4." + std::to_string(i), "", comments, out);
    out << "## Enums\n\n";
    for (int i = 0; i < file.enum_type_size(); ++i) PrintEnum(file.enum_type(i), "5." + std::to_string(i), "", comments, out);
    return 0;
  }
  std::cerr << "proto-doc: " << argv[2] << " is not in " << argv[1] << "\n";
  return 1;
}
