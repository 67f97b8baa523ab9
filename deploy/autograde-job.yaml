# Autograding a class as a Kubernetes Indexed Job (deploy/README.md): SHARDS pods, each grading
# every SHARDS-th collected student (python -m course_tools.grading.grade --shard K/N, K its completion
# index) in the instructor's course directory, with nbgrader's Autograde and the course's judge.
# Collect first (formgrader or nbgrader collect), then:
#
#   kubectl create secret generic robot-motion-grading-secret --from-file=secret=grading-secret
#   kubectl apply -f deploy/autograde-job.yaml      # edit ASSIGNMENT, completions and SHARDS
#   kubectl wait --for=condition=complete job/robot-motion-autograde --timeout=2h
#
# Rerun it (delete the Job, apply again) to grade what failed: without --force a shard grades
# only its students not graded yet.
apiVersion: batch/v1
kind: Job
metadata:
  name: robot-motion-autograde
spec:
  completionMode: Indexed
  completions: 4        # = SHARDS below
  parallelism: 4
  backoffLimitPerIndex: 1
  template:
    spec:
      restartPolicy: Never
      securityContext:
        runAsUser: 1000   # jovyan, the owner of the course directory in the instructor's pod
        runAsGroup: 100
        fsGroup: 100
      containers:
        - name: autograde
          image: robot-motion-instructor:0.2.0   # deploy/Dockerfile --target instructor
          command: ["python", "-m", "course_tools.grading.grade"]
          args:
            - "$(ASSIGNMENT)"
            - "--jobs"
            - "1"
            - "--shard"
            - "$(SHARD)/$(SHARDS)"
            - "--course"
            - "/home/jovyan/course"
          env:
            - name: ASSIGNMENT
              value: 1.7-exponential-coordinates
            - name: SHARDS
              value: "4"
            - name: SHARD
              valueFrom:
                fieldRef:
                  fieldPath: metadata.annotations['batch.kubernetes.io/job-completion-index']
            - name: COURSE_GRADING_SECRET   # the per-student cases (docs/instructor-guide.md)
              valueFrom:
                secretKeyRef:
                  name: robot-motion-grading-secret
                  key: secret
          resources:
            requests:
              cpu: "1"
              memory: 3Gi
            limits:
              cpu: "2"
              memory: 6Gi   # a kernel may map 4 GiB, a judged process 2 GiB (docs/judge.md)
          volumeMounts:
            - name: course
              mountPath: /home/jovyan/course
      volumes:
        - name: course
          persistentVolumeClaim:
            claimName: robot-motion-course
