# Helm values for the zero-to-jupyterhub chart (deploy/README.md):
#
#   kubectl apply -f deploy/volumes.yaml
#   helm upgrade --install robot-motion jupyterhub/jupyterhub --values deploy/z2jh-values.yaml
#
# Every user pod runs the students' image (the student side alone, deploy/Dockerfile) and mounts
# the nbgrader exchange; the instructors' pods run the instructors' image instead, also mount the
# course directory and run formgrader (nbgrader's documentation: one
# instructor grading in their own server; several graders share a JupyterHub service).

singleuser:
  image:
    name: robot-motion-student   # deploy/Dockerfile --target student, in your cluster's registry
    tag: "0.2.0"
  defaultUrl: /lab
  startTimeout: 300
  memory:
    guarantee: 1G
    limit: 2G
  cpu:
    limit: 2
  # The students' Jupyter configuration (no formgrader, the Assignment List) and nbgrader's
  # exchange (hub/jupyter_config/student/nbgrader_config.py reads these two variables).
  extraEnv:
    JUPYTER_CONFIG_PATH: /opt/robot-motion/hub/jupyter_config/student
    ROBOT_MOTION_EXCHANGE: /srv/nbgrader/exchange
    ROBOT_MOTION_COURSE_ID: robot-motion
  storage:
    type: dynamic        # each user's home, a volume of its own
    capacity: 2Gi
    extraVolumes:
      - name: nbgrader-exchange
        persistentVolumeClaim:
          claimName: nbgrader-exchange
    extraVolumeMounts:
      - name: nbgrader-exchange
        mountPath: /srv/nbgrader/exchange

hub:
  config:
    JupyterHub:
      # The instructors: their pods get the course directory and formgrader (extraConfig).
      load_groups:
        instructors:
          users:
            - instructor
    Authenticator:
      admin_users:
        - instructor
    # Set your authenticator (e.g. GitHubOAuthenticator, GenericOAuthenticator) and its
    # allowed users here: zero-to-jupyterhub's "Authentication" page.
  extraConfig:
    robot-motion-instructors: |
      # An instructor's pod also mounts the course directory (gradebook, submitted/,
      # autograded/) at ~/course, reads the course's nbgrader_config.py and opens formgrader.
      COURSE_CLAIM = "robot-motion-course"
      COURSE_MOUNT = "/home/jovyan/course"
      # deploy/Dockerfile --target instructor: the grader and the declarations, which the
      # students' image leaves out.
      INSTRUCTOR_IMAGE = "robot-motion-instructor:0.2.0"

      def with_item(items, item):
          """KubeSpawner takes volumes (and mounts) as a list, or as a dict by name."""
          if isinstance(items, dict):
              return {**items, item["name"]: item}
          return [*items, item]

      def robot_motion_instructors(spawner):
          if "instructors" not in [group.name for group in spawner.user.groups]:
              return
          spawner.volumes = with_item(
              spawner.volumes,
              {"name": "course", "persistentVolumeClaim": {"claimName": COURSE_CLAIM}},
          )
          spawner.volume_mounts = with_item(
              spawner.volume_mounts, {"name": "course", "mountPath": COURSE_MOUNT}
          )
          spawner.environment = {
              **spawner.environment,
              "JUPYTER_CONFIG_PATH": "/opt/robot-motion/hub/jupyter_config/instructor:"
              + COURSE_MOUNT,
          }
          spawner.default_url = "/lab?formgrader=true"
          spawner.image = INSTRUCTOR_IMAGE

      c.KubeSpawner.pre_spawn_hook = robot_motion_instructors
