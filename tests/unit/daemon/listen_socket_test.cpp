// The listening socket: own bind with mode and group, a stale socket replaced, a live one never stolen,
// clear errors for a missing folder, a non-socket file and an unknown group, the file removed on shutdown.
#include <grp.h>
#include <sys/stat.h>

#include <fstream>

#include "daemon/server/listen_socket.hpp"
#include "tests/unit/daemon/pose_server_rig.hpp"

namespace lineloc::daemon::testing {
namespace {

ServerOptions options_at(const std::string& path) {
  ServerOptions o;
  o.socket_path = path;
  o.systemd_activation = false;
  return o;
}

TEST(ListenSocket, BindsWithTheConfiguredModeAndRemovesTheFileOnShutdown) {
  TempDir dir;
  const std::string path = dir.path + "/lineloc.sock";
  FakePoseService service;
  {
    auto server = PoseServer::create(options_at(path), service);
    ASSERT_TRUE(server.ok()) << server.error().message;
    struct stat st {};
    ASSERT_EQ(::stat(path.c_str(), &st), 0);
    EXPECT_TRUE(S_ISSOCK(st.st_mode));
    EXPECT_EQ(st.st_mode & 07777, 0660u);
    EXPECT_FALSE((*server)->from_systemd());
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(ListenSocket, SetsTheConfiguredGroup) {
  TempDir dir;
  const std::string path = dir.path + "/lineloc.sock";
  const group* own = ::getgrgid(::getgid());
  ASSERT_NE(own, nullptr);
  ServerOptions o = options_at(path);
  o.socket_group = own->gr_name;
  o.socket_mode = 0600;
  auto socket = open_listen_socket(o);
  ASSERT_TRUE(socket.ok()) << socket.error().message;
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_gid, ::getgid());
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  remove_socket_file(*socket);
}

TEST(ListenSocket, AnUnknownGroupIsAnErrorNamingItAndLeavesNoFile) {
  TempDir dir;
  ServerOptions o = options_at(dir.path + "/lineloc.sock");
  o.socket_group = "no-such-group-lineloc";
  auto socket = open_listen_socket(o);
  ASSERT_FALSE(socket.ok());
  EXPECT_NE(socket.error().message.find("'no-such-group-lineloc' does not exist"), std::string::npos)
      << socket.error().message;
  EXPECT_FALSE(std::filesystem::exists(o.socket_path));
}

TEST(ListenSocket, ReplacesAStaleSocket) {
  TempDir dir;
  const std::string path = dir.path + "/lineloc.sock";
  {
    auto first = open_listen_socket(options_at(path));
    ASSERT_TRUE(first.ok()) << first.error().message;
  }  // closed without removing the file: what a crashed daemon leaves
  ASSERT_TRUE(std::filesystem::exists(path));
  FakePoseService service;
  auto server = PoseServer::create(options_at(path), service);
  ASSERT_TRUE(server.ok()) << server.error().message;
  TestClient client(path);
  EXPECT_TRUE(client.connected());
}

TEST(ListenSocket, RefusesToStealALiveSocket) {
  TempDir dir;
  const std::string path = dir.path + "/lineloc.sock";
  FakePoseService service;
  auto first = PoseServer::create(options_at(path), service);
  ASSERT_TRUE(first.ok()) << first.error().message;
  auto second = PoseServer::create(options_at(path), service);
  ASSERT_FALSE(second.ok());
  EXPECT_NE(second.error().message.find("another server is listening on " + path), std::string::npos)
      << second.error().message;
  TestClient client(path);  // the first one still owns the path
  EXPECT_TRUE(client.connected());
}

TEST(ListenSocket, ClearErrorsForAMissingFolderAndANonSocketFile) {
  TempDir dir;
  auto missing = open_listen_socket(options_at(dir.path + "/no/such/dir/lineloc.sock"));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find(dir.path + "/no/such/dir does not exist"), std::string::npos)
      << missing.error().message;
  const std::string file = dir.path + "/plain";
  std::ofstream(file) << "data";
  auto not_socket = open_listen_socket(options_at(file));
  ASSERT_FALSE(not_socket.ok());
  EXPECT_NE(not_socket.error().message.find("is not a socket"), std::string::npos)
      << not_socket.error().message;
  EXPECT_TRUE(std::filesystem::exists(file));
}

TEST(ListenSocket, OptionsAreValidatedFirst) {
  ServerOptions o = options_at("/tmp/" + std::string(200, 'a') + ".sock");
  o.max_clients = 0;
  o.tick_interval = std::chrono::milliseconds(1000);
  auto socket = open_listen_socket(o);
  ASSERT_FALSE(socket.ok());
  EXPECT_NE(socket.error().message.find("longer than 107 bytes"), std::string::npos)
      << socket.error().message;
  EXPECT_NE(socket.error().message.find("max_clients"), std::string::npos);
  EXPECT_NE(socket.error().message.find("tick_interval"), std::string::npos);
}

}  // namespace
}  // namespace lineloc::daemon::testing
