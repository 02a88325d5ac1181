// XmlRpcMasterClient against real XML-RPC servers in this process: a scripted master
// whose answers the tests choose (well-formed, malformed, faults), a port nobody
// listens on, and a server that accepts connections and never answers.
#include "roam_peer_sync/xmlrpc_master_client.h"

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>
#include <xmlrpcpp/XmlRpcException.h>
#include <xmlrpcpp/XmlRpcServer.h>
#include <xmlrpcpp/XmlRpcServerMethod.h>

#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <thread>

using namespace roam::peer_sync;
using XmlRpc::XmlRpcValue;

namespace {

XmlRpcValue list(std::initializer_list<XmlRpcValue> values) {
  XmlRpcValue v;
  v.setSize(0);
  for (const XmlRpcValue& x : values) v[v.size()] = x;
  return v;
}

XmlRpcValue ok(const XmlRpcValue& value) { return list({1, "ok", value}); }

// A master whose every method answers what the test put in `answers`, and records
// the parameters of each call.
class ScriptedMaster {
 public:
  ScriptedMaster() {
    for (const char* m : {"getSystemState", "getTopicTypes", "lookupNode", "registerPublisher", "unregisterPublisher"})
      methods_.push_back(std::make_unique<Method>(m, this));
    EXPECT_TRUE(server_.bindAndListen(0));
    thread_ = std::thread([this] {
      while (!stop_) server_.work(0.01);
    });
  }
  ~ScriptedMaster() {
    stop_ = true;
    thread_.join();
    server_.shutdown();
  }
  MasterAddress address() { return {"127.0.0.1", server_.get_port()}; }
  void answer(const std::string& method, const XmlRpcValue& a) {
    std::lock_guard<std::mutex> lock(mutex_);
    answers_[method] = a;
  }
  XmlRpcValue lastParams(const std::string& method) {
    std::lock_guard<std::mutex> lock(mutex_);
    return params_[method];
  }

 private:
  struct Method : XmlRpc::XmlRpcServerMethod {
    Method(const std::string& name, ScriptedMaster* m) : XmlRpcServerMethod(name, &m->server_), master(m) {}
    void execute(XmlRpcValue& params, XmlRpcValue& result) override {
      std::lock_guard<std::mutex> lock(master->mutex_);
      master->params_[name()] = params;
      const auto a = master->answers_.find(name());
      if (a == master->answers_.end()) throw XmlRpc::XmlRpcException("no answer scripted for " + name());
      result = a->second;
    }
    ScriptedMaster* master;
  };

  XmlRpc::XmlRpcServer server_;
  std::vector<std::unique_ptr<Method>> methods_;
  std::mutex mutex_;
  std::map<std::string, XmlRpcValue> answers_, params_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// A TCP port that accepts connections (the kernel's backlog does) and never answers.
class SilentServer {
 public:
  SilentServer() : fd_(socket(AF_INET, SOCK_STREAM, 0)) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    EXPECT_EQ(bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof(a)), 0);
    EXPECT_EQ(listen(fd_, 4), 0);
    socklen_t len = sizeof(a);
    getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
  }
  ~SilentServer() { close(fd_); }
  int port() const { return port_; }

 private:
  int fd_;
  int port_ = 0;
};

double secondsOf(const std::function<void()>& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

TEST(XmlRpcMasterClient, ReadsAWellFormedMaster) {
  ScriptedMaster master;
  master.answer("getSystemState",
                ok(list({list({list({"/robot2/roam/map_out", list({"/robot2/consensus"})})}), list({}), list({})})));
  master.answer("getTopicTypes", ok(list({list({"/robot2/roam/map_out", "roam/SemanticOctomap"})})));
  master.answer("lookupNode", ok("http://127.0.0.1:4242/"));
  master.answer("registerPublisher", ok(list({})));
  master.answer("unregisterPublisher", ok(1));
  XmlRpcMasterClient client(master.address(), "/robot1/peer_sync", 1.0);

  EXPECT_EQ(client.publishers(), (TopicPublishers{{"/robot2/roam/map_out", {"/robot2/consensus"}}}));
  EXPECT_EQ(client.topicTypes(), (TopicTypes{{"/robot2/roam/map_out", "roam/SemanticOctomap"}}));
  EXPECT_EQ(client.lookupNode("/robot2/consensus"), "http://127.0.0.1:4242/");
  EXPECT_EQ(master.lastParams("lookupNode"), list({"/robot1/peer_sync", "/robot2/consensus"}));

  const Registration r{"/robot2/roam/map_out", "roam/SemanticOctomap", "/robot1/peer_sync/robot2/robot2/consensus",
                       "http://127.0.0.1:4242/"};
  client.registerPublisher(r);
  EXPECT_EQ(master.lastParams("registerPublisher"),
            list({r.caller_id, "/robot2/roam/map_out", "roam/SemanticOctomap", "http://127.0.0.1:4242/"}));
  client.unregisterPublisher(r);
  EXPECT_EQ(master.lastParams("unregisterPublisher"), list({r.caller_id, "/robot2/roam/map_out", r.caller_api}));
}

TEST(XmlRpcMasterClient, MalformedAnswersAndFaultsThrowAndTheClientStaysUsable) {
  ScriptedMaster master;
  XmlRpcMasterClient client(master.address(), "/robot1/peer_sync", 1.0);
  master.answer("getSystemState", ok("not a state"));
  EXPECT_THROW(client.publishers(), MasterApiError);
  master.answer("getSystemState", list({1, "ok"}));
  EXPECT_THROW(client.publishers(), MasterApiError);
  master.answer("getTopicTypes", ok(list({list({"/a"})})));
  EXPECT_THROW(client.topicTypes(), MasterApiError);
  master.answer("lookupNode", list({-1, "unknown node [/x]", ""}));
  EXPECT_THROW(client.lookupNode("/x"), MasterApiError);
  master.answer("lookupNode", ok(7));
  EXPECT_THROW(client.lookupNode("/x"), MasterApiError);
  // No answer scripted: the server sends an XML-RPC fault.
  try {
    client.registerPublisher({"/t", "std_msgs/String", "/c", "http://h:1/"});
    FAIL();
  } catch (const MasterApiError& e) {
    EXPECT_NE(std::string(e.what()).find("fault"), std::string::npos) << e.what();
  }
  master.answer("lookupNode", ok("http://h:2/"));
  EXPECT_EQ(client.lookupNode("/x"), "http://h:2/");
}

TEST(XmlRpcMasterClient, NobodyListeningFailsAtOnce) {
  int port = 0;
  {
    SilentServer closed;  // a port that was free a moment ago and is closed again
    port = closed.port();
  }
  XmlRpcMasterClient client({"127.0.0.1", port}, "/robot1/peer_sync", 2.0);
  EXPECT_LT(secondsOf([&] { EXPECT_THROW(client.publishers(), MasterApiError); }), 0.5);
}

TEST(XmlRpcMasterClient, ASilentServerTimesOut) {
  SilentServer silent;
  XmlRpcMasterClient client({"127.0.0.1", silent.port()}, "/robot1/peer_sync", 0.3);
  const double s = secondsOf([&] {
    try {
      client.publishers();
      ADD_FAILURE() << "a server that never answers gave an answer";
    } catch (const MasterApiError& e) {
      EXPECT_NE(std::string(e.what()).find("no answer within"), std::string::npos) << e.what();
    }
  });
  EXPECT_GE(s, 0.29);
  EXPECT_LT(s, 0.45);
}
