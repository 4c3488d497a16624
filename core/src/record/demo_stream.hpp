// What the child process that reads a dataset with libhdf5 sends back (record/demos.hpp):
// a flat list of values, each named by its HDF5 path ("data/demo_0/time"; an attribute as
// "data/demo_0@phase"). The parent decodes it with every length checked against what is
// left of the stream and of its budget: even a child whose memory a crafted file corrupted
// cannot make hebbsim read or allocate past what it sent.
#pragma once

#include <cstdint>
#include <hebbsim/files.hpp>
#include <map>
#include <string>
#include <vector>

namespace hebbsim::demo_stream {

struct Value {
  enum Kind : char { Int = 'i', Real = 'f', Text = 's', Array = 'a', Refused = 'x' } kind;
  long long i = 0;
  double f = 0;
  std::string text;                 // Text; Refused: why the child did not read it
  std::vector<std::uint64_t> dims;  // Array: 1 or 2 of them
  std::vector<double> data;         // Array: their product of values
};

// The child's side: appends one record to `out`.
void put(std::string& out, const std::string& name, const Value& value);
// The last record of a child that stops: what is wrong with the file, and where.
void put_error(std::string& out, const std::string& message);

// The parent's side. `error` gets the child's own error record, if it sent one. Throws
// std::runtime_error at the first malformed record.
std::map<std::string, Value> decode(const std::string& bytes, ParseBudget& budget,
                                    std::string& error);

}  // namespace hebbsim::demo_stream
