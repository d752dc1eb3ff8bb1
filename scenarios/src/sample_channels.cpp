#include "sample_channels.h"

namespace s2sim::scenarios {

void write_ego_samples(GridWriter& w, std::span<const EgoSample> samples) {
  ChannelWriter x(w, kPositionScale), y(w, kPositionScale), h(w, kHeadingScale);
  ChannelWriter vx(w, kRateScale), vy(w, kRateScale), ax(w, kRateScale), ay(w, kRateScale);
  for (const EgoSample& e : samples) {
    x.put(e.x);
    y.put(e.y);
    h.put(e.heading);
    vx.put(e.vx);
    vy.put(e.vy);
    ax.put(e.ax);
    ay.put(e.ay);
  }
}

void read_ego_samples(GridReader& r, std::span<EgoSample> samples) {
  ChannelReader x(r, kPositionScale), y(r, kPositionScale), h(r, kHeadingScale);
  ChannelReader vx(r, kRateScale), vy(r, kRateScale), ax(r, kRateScale), ay(r, kRateScale);
  for (EgoSample& e : samples) {
    e.x = x.get();
    e.y = y.get();
    e.heading = h.get();
    e.vx = vx.get();
    e.vy = vy.get();
    e.ax = ax.get();
    e.ay = ay.get();
  }
}

void write_object_samples(GridWriter& w, std::span<const ObjectSample> samples) {
  ChannelWriter x(w, kPositionScale), y(w, kPositionScale), h(w, kHeadingScale);
  ChannelWriter vx(w, kRateScale), vy(w, kRateScale);
  for (const ObjectSample& s : samples) {
    if (!s.present) continue;
    x.put(s.x);
    y.put(s.y);
    h.put(s.heading);
    vx.put(s.vx);
    vy.put(s.vy);
  }
}

void read_object_samples(GridReader& r, std::span<ObjectSample> samples) {
  ChannelReader x(r, kPositionScale), y(r, kPositionScale), h(r, kHeadingScale);
  ChannelReader vx(r, kRateScale), vy(r, kRateScale);
  for (ObjectSample& s : samples) {
    if (!s.present) continue;
    s.x = x.get();
    s.y = y.get();
    s.heading = h.get();
    s.vx = vx.get();
    s.vy = vy.get();
  }
}

}  // namespace s2sim::scenarios
