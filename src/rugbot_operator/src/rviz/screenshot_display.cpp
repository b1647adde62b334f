// SPDX-License-Identifier: BSD-3-Clause
// rviz display that saves a PNG of the 3D view on request (service `~screenshot`), once the
// other displays have data. rviz has no screenshot service of its own; this one renders
// in-process through the render window, so it needs no window grabber and no real display.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <map>

#include <OgreCamera.h>
#include <OgreRenderWindow.h>
#include <OgreViewport.h>
#include <QImage>
#include <QPainter>
#include <QWidget>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rviz/display.h>
#include <rviz/display_context.h>
#include <rviz/display_group.h>
#include <rviz/properties/ros_topic_property.h>
#include <rviz/properties/status_property.h>
#include <topic_tools/shape_shifter.h>
#include <rviz/render_panel.h>
#include <rviz/view_controller.h>
#include <rviz/view_manager.h>
#include <rviz/visualization_manager.h>
#include <rviz/window_manager_interface.h>

#include "rugbot_msgs/Screenshot.h"
#include "rugbot_operator/screenshot_request.h"

namespace rugbot_operator {

class ScreenshotDisplay : public rviz::Display {
 public:
  ScreenshotDisplay() = default;
  ~ScreenshotDisplay() override {
    if (spinner_) spinner_->stop();
    service_.shutdown();
  }

 protected:
  void onInitialize() override {
    // The service runs on its own queue and thread: its callback blocks until the GUI thread,
    // in update(), has taken the picture, so rviz keeps rendering meanwhile.
    ros::NodeHandle pnh("~");
    pnh.setCallbackQueue(&queue_);
    service_ = pnh.advertiseService("screenshot", &ScreenshotDisplay::screenshotCb, this);
    // Two threads: one may block in the service while the other counts probed messages.
    spinner_ = std::make_unique<ros::AsyncSpinner>(2, &queue_);
    spinner_->start();
    setStatus(rviz::StatusProperty::Ok, "Service", QString::fromStdString(service_.getService()));
  }

  void update(float /*wall_dt*/, float /*ros_dt*/) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!pending_ || result_) return;
    const ScreenshotRequest::Step step = pending_->update(displayStates(), context_->getFrameCount(), now());
    if (step == ScreenshotRequest::Step::kTimedOut) {
      result_ = Result{false, pending_->failure()};
    } else if (step == ScreenshotRequest::Step::kCapture) {
      result_ = capture(path_, whole_window_);
    }
    if (result_) done_.notify_all();
    context_->queueRender();  // keep frames coming while a request waits
  }

 private:
  struct Result {
    bool success;
    std::string message;
  };

  static double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }

  std::vector<DisplayState> displayStates() {
    std::vector<DisplayState> out;
    collect(context_->getRootDisplayGroup(), &out);
    return out;
  }

  void collect(rviz::DisplayGroup* group, std::vector<DisplayState>* out) {
    for (int i = 0; i < group->numDisplays(); ++i) {
      rviz::Display* d = group->getDisplayAt(i);
      if (d == this) continue;
      if (auto* sub = dynamic_cast<rviz::DisplayGroup*>(d)) {
        if (d->isEnabled()) collect(sub, out);
        continue;
      }
      DisplayState s;
      s.name = d->getName().toStdString();
      s.enabled = d->isEnabled();
      auto* status = dynamic_cast<rviz::StatusProperty*>(d->subProp("Status"));
      s.ok = !status || status->getLevel() == rviz::StatusProperty::Ok;
      probe(d, &s);
      if (status && !s.ok) {
        for (int c = 0; c < status->numChildren(); ++c) {
          auto* child = dynamic_cast<rviz::StatusProperty*>(status->childAt(c));
          if (child && child->getLevel() != rviz::StatusProperty::Ok)
            s.status_text += (s.status_text.empty() ? "" : ", ") + child->getName().toStdString() +
                             " (" + child->getValue().toString().toStdString() + ")";
        }
      }
      out->push_back(s);
    }
  }

  // Many displays (LaserScan, PointCloud2, MarkerArray) stay OK without any message, so the
  // awaited topics are probed directly: any type, counted per topic since the request.
  void probe(rviz::Display* d, DisplayState* s) {
    rviz::RosTopicProperty* topic = nullptr;
    for (int c = 0; c < d->numChildren() && !topic; ++c)
      topic = dynamic_cast<rviz::RosTopicProperty*>(d->childAt(c));
    if (!topic || topic->getTopicStd().empty()) return;
    s->topic = ros::names::resolve(topic->getTopicStd());
    auto it = probes_.find(s->topic);
    if (it == probes_.end()) {
      auto counter = std::make_shared<std::atomic<bool>>(false);
      ros::NodeHandle nh;
      nh.setCallbackQueue(&queue_);
      ros::Subscriber sub = nh.subscribe<topic_tools::ShapeShifter>(
          s->topic, 1, [counter](const topic_tools::ShapeShifter::ConstPtr&) { *counter = true; });
      it = probes_.emplace(s->topic, Probe{sub, counter}).first;
    }
    s->received = *it->second.received;
  }

  static Ogre::Camera* viewCamera(rviz::VisualizationManager* manager) {
    rviz::ViewController* view = manager->getViewManager() ? manager->getViewManager()->getCurrent() : nullptr;
    Ogre::Camera* camera = view ? view->getCamera() : nullptr;
    return camera && camera->getViewport() ? camera : nullptr;
  }

  // What the picture is drawn with, in rviz's log: a picture at the wrong scale is told apart
  // from a wrong scene by the projection (for a top-down view, 2 * Scale / width [1/px]), and
  // `before` says whether the view had to set it again.
  static void logCamera(rviz::VisualizationManager* manager, Ogre::RenderWindow* window, const Ogre::Matrix4& before) {
    Ogre::Camera* camera = viewCamera(manager);
    if (!camera) return;
    const Ogre::Matrix4& proj = camera->getProjectionMatrix();
    const std::string again =
        before == proj ? "" : " (set again by the view: proj[0][0] was " + std::to_string(before[0][0]) + ")";
    ROS_INFO("screenshot: view %s, window %ux%u, viewport %dx%d, %s projection%s, proj[0][0] %g, proj[1][1] %g%s",
             manager->getViewManager()->getCurrent()->getClassId().toStdString().c_str(), window->getWidth(),
             window->getHeight(), camera->getViewport()->getActualWidth(), camera->getViewport()->getActualHeight(),
             camera->getProjectionType() == Ogre::PT_ORTHOGRAPHIC ? "orthographic" : "perspective",
             camera->isCustomProjectionMatrixEnabled() ? " (custom)" : "", proj[0][0], proj[1][1],
             again.c_str());
  }

  Result capture(const std::string& path, bool whole_window) {
    auto* manager = dynamic_cast<rviz::VisualizationManager*>(context_);
    if (!manager || !manager->getRenderPanel() || !manager->getRenderPanel()->getRenderWindow())
      return {false, "rviz has no render window"};
    // Write beside the target and rename, so a waiting reader never sees half a file.
    const std::string part = path + ".part.png";
    try {
      Ogre::RenderWindow* window = manager->getRenderPanel()->getRenderWindow();
      // The view sets the camera in its update, after the displays' (this one's among them); a
      // resize of the 3D view in between (the window still settling) left rviz's render widget's
      // own orthographic projection, 1 px a metre, and a top-down picture 30 times too small.
      Ogre::Camera* camera = viewCamera(manager);
      const Ogre::Matrix4 before = camera ? camera->getProjectionMatrix() : Ogre::Matrix4::ZERO;
      if (camera) manager->getViewManager()->update(0.f, 0.f);
      logCamera(manager, window, before);
      window->update();
      window->writeContentsToFile(part);
    } catch (const std::exception& e) {
      return {false, std::string("could not write ") + path + ": " + e.what()};
    }
    if (whole_window) {
      // Qt grabs the panels; the 3D view is Ogre's and comes out blank in a grab, so its own
      // picture is painted where its panel sits.
      QWidget* top = context_->getWindowManager() ? context_->getWindowManager()->getParentWindow() : nullptr;
      if (!top) return {false, "rviz has no main window to grab"};
      top = top->window();
      QImage shot = top->grab().toImage();
      const QImage view(QString::fromStdString(part));
      QWidget* panel = manager->getRenderPanel();
      QPainter painter(&shot);
      painter.drawImage(QRect(panel->mapTo(top, QPoint(0, 0)), panel->size()), view);
      painter.end();
      if (!shot.save(QString::fromStdString(part), "PNG")) return {false, "could not write " + part};
    }
    if (std::rename(part.c_str(), path.c_str()) != 0)
      return {false, "could not move " + part + " to " + path};
    return {true, path};
  }

  bool screenshotCb(rugbot_msgs::Screenshot::Request& req, rugbot_msgs::Screenshot::Response& res) {
    const double timeout = req.timeout > 0.0 ? req.timeout : 30.0;
    std::unique_lock<std::mutex> lock(mutex_);
    if (pending_) {
      res.success = false;
      res.message = "another screenshot is in progress";
      return true;
    }
    if (req.path.empty()) {
      res.success = false;
      res.message = "no path given";
      return true;
    }
    pending_.emplace(req.wait_for, now() + timeout);
    path_ = req.path;
    whole_window_ = req.window;
    result_.reset();
    const bool answered = done_.wait_for(lock, std::chrono::duration<double>(timeout + 10.0),
                                         [this] { return result_.has_value(); });
    res.success = answered && result_->success;
    res.message = answered ? result_->message : "rviz stopped rendering (no frames)";
    pending_.reset();
    result_.reset();
    probes_.clear();
    return true;
  }

  ros::CallbackQueue queue_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
  ros::ServiceServer service_;

  std::mutex mutex_;  // guards the request between the service thread and the GUI thread
  std::condition_variable done_;
  std::optional<ScreenshotRequest> pending_;
  std::optional<Result> result_;
  std::string path_;
  bool whole_window_ = false;
  struct Probe {
    ros::Subscriber sub;
    std::shared_ptr<std::atomic<bool>> received;
  };
  std::map<std::string, Probe> probes_;  // per request, created in the GUI thread
};

}  // namespace rugbot_operator

#include <pluginlib/class_list_macros.hpp>
PLUGINLIB_EXPORT_CLASS(rugbot_operator::ScreenshotDisplay, rviz::Display)
