/* A test plugin for isolation: plans like a constant 4 m/s policy, and crashes the process on
 * the scene whose token its config names. Config lines: mode=abort|exit|exit0|segv (what crashing
 * means; exit0_create: exit(0) in create, before any scene), token=T (the scene that crashes it),
 * inputs=N (S2simPolicyInput bits to ask for), thread_safe=0|1. Pose y values report the ABI v1
 * images it received (see plan()). */
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <s2sim/policy/plugin_abi.h>

typedef struct Crashing {
  char mode[16];
  char token[128];
  uint32_t inputs;
  int32_t thread_safe;
} Crashing;

static void read_value(const char* config, const char* key, char* out, size_t size) {
  const size_t n = strlen(key);
  const char* line = config;
  while (line && *line) {
    const char* end = strchr(line, '\n');
    const size_t len = end ? (size_t)(end - line) : strlen(line);
    if (len > n && strncmp(line, key, n) == 0 && line[n] == '=') {
      size_t v = len - n - 1;
      if (v >= size) v = size - 1;
      memcpy(out, line + n + 1, v);
      out[v] = '\0';
      return;
    }
    line = end ? end + 1 : NULL;
  }
}

static void* create(const char* config) {
  Crashing* p = (Crashing*)calloc(1, sizeof(Crashing));
  char number[32] = "";
  if (!p) return NULL;
  strcpy(p->mode, "abort");
  read_value(config ? config : "", "mode", p->mode, sizeof p->mode);
  read_value(config ? config : "", "token", p->token, sizeof p->token);
  read_value(config ? config : "", "inputs", number, sizeof number);
  p->inputs = (uint32_t)strtoul(number, NULL, 10);
  number[0] = '\0';
  read_value(config ? config : "", "thread_safe", number, sizeof number);
  p->thread_safe = number[0] == '1';
  if (strcmp(p->mode, "exit0_create") == 0) exit(0);
  return p;
}

static int32_t describe(void* h, S2simPolicyInfo* info) {
  const Crashing* p = (const Crashing*)h;
  info->name = "crashing";
  info->abi_version = S2SIM_POLICY_ABI_VERSION;
  info->inputs = p->inputs;
  info->thread_safe = p->thread_safe;
  return S2SIM_OK;
}

static int32_t plan(void* h, const S2simObservation* obs, S2simTrajectory* out) {
  const Crashing* p = (const Crashing*)h;
  uint32_t i;
  if (p->token[0] && strcmp(obs->scene_token, p->token) == 0) {
    if (strcmp(p->mode, "exit") == 0) _exit(3);
    if (strcmp(p->mode, "exit0") == 0)
      exit(0); /* in-process, this once ended a run "successfully" */
    if (strcmp(p->mode, "segv") == 0) raise(SIGSEGV);
    abort();
  }
  for (i = 0; i < 8; ++i) {
    out->poses[i].x = 2.0 * (i + 1);
    out->poses[i].y = 0.0;
    out->poses[i].heading = 0.0;
  }
  /* What arrived as ABI v1 images (rebuilt by policy-host from the protocol's cameras): their
   * number, and the first one's width, height and first byte. */
  out->poses[0].y = obs->num_images;
  if (obs->num_images > 0) {
    out->poses[1].y = obs->images[0].width;
    out->poses[2].y = obs->images[0].height;
    out->poses[3].y = obs->images[0].data[0];
    out->poses[4].y = obs->images[0].name && strcmp(obs->images[0].name, "cam_f0") == 0;
  }
  out->num_poses = 8;
  out->interval_s = 0.5;
  return S2SIM_OK;
}

static const char* last_error(void* h) {
  (void)h;
  return "";
}

static void destroy(void* h) {
  free(h);
}

static const S2simPolicyApi kApi = {
    S2SIM_POLICY_API_HEADER, create, describe, plan, last_error, destroy};

S2SIM_POLICY_EXPORT const S2simPolicyApi* s2sim_policy_entry(void) {
  return &kApi;
}
