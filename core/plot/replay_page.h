#pragma once
// The replay page's own HTML, CSS and JavaScript around the data replay_html.cpp builds. The page
// needs only the inlined three.js (any release with a classic build defining THREE: Debian's
// libjs-three 111 is what the set-up script installs) and draws with its own small orbit control.
//
// Test interface, once window.ringtossReady is true (window.ringtossError holds a message if the
// page could not start):
//   ringtoss.seek(t_s)               show plan time t_s (paused), rendered at once
//   ringtoss.project([x, y, z])      a world point -> {x, y} in CSS pixels of the window
//   ringtoss.thrownPoints()          world points on the thrown object now (its tube's centre
//                                    circle for the ring, points on its axis for the peg)
//   ringtoss.thrownPosition()        its frame's origin now; ringtoss.linkPosition(NAME) a link's
//   ringtoss.measureFps(ms)          plays for ms milliseconds; resolves to the frames per second
//   ringtoss.data                    the data (ringtoss.data.check: C++'s values at the release)

#include <string>

namespace ringtoss::plot {

// The whole page: title (escaped here), the library's text and the data object (JSON).
std::string ReplayPageHtml(const std::string& title, const std::string& three_js, const std::string& data_json);

}  // namespace ringtoss::plot
