// Remote-policy replies (policy/src/remote_protocol.cpp, the client side). Input: one selector
// byte, then a msgpack payload. Selector 0: a server hello; n > 0: the reply to request 7 with
// (n - 1) % 4 + 1 observations. A reply that decodes holds exactly that many results, each a
// plan or an error.

#include <array>
#include <span>
#include <string>

#include <s2sim/policy/remote_protocol.h>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace remote = s2sim::policy::remote;
  if (size == 0) return 0;
  const std::span<const std::uint8_t> payload(data + 1, size - 1);
  static const std::array<std::string, 4> tokens = {"0000000000000001", "0000000000000002",
                                                    "0000000000000003", "0000000000000004"};
  try {
    if (data[0] == 0) {
      (void)remote::decode_server_hello(payload);
    } else {
      const std::size_t count = (data[0] - 1u) % 4u + 1u;
      const remote::Reply reply =
          remote::decode_reply(payload, 7, std::span<const std::string>(tokens.data(), count));
      if (reply.id != 7 || reply.results.size() != count) {
        s2sim::fuzz::property_violated("decode_reply accepted a reply to another request");
      }
      for (const remote::PlanResult& r : reply.results) {
        if (!r.plan && r.error.empty())
          s2sim::fuzz::property_violated("result without plan or error");
      }
    }
  } catch (const remote::ProtocolError&) {
  } catch (const remote::ServerRefused&) {
  }
  return 0;
}
