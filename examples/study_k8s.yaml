# A design study as a Kubernetes indexed Job: each of the Job's completions runs one shard
# of the same study (--shard-from-env k8s: the 0-based JOB_COMPLETION_INDEX, N from
# --shards, which must equal `completions`) into a shared volume; once the Job is complete,
# one `acmlab study merge` joins the parts (and checks that no point is missing or doubled):
#
#   kubectl apply -f examples/study_k8s.yaml
#   kubectl wait --for=condition=complete job/acmlab-study --timeout=1h
#   acmlab study merge /data/study-part-*.csv --out study.csv --plot study.png
#
# A pod that is evicted and restarted continues its partial file (--resume). The image is any
# with acmlab on PATH (built from this repository's `cargo build --release`); the claim
# `acmlab-studies` is a ReadWriteMany volume all pods share. tests/study_k8s.rs runs the
# container arguments below for every completion index, as the Job would, and merges them.
apiVersion: batch/v1
kind: Job
metadata:
  name: acmlab-study
spec:
  completionMode: Indexed
  completions: 3
  parallelism: 3
  backoffLimit: 6
  template:
    spec:
      restartPolicy: OnFailure
      containers:
        - name: acmlab
          image: acmlab:latest
          command: ["acmlab"]
          args:
            - study
            - --vary
            - excitation.frequency_hz=0.3:3:log:6
            - --vary
            - flap.counterweight_mass_kg=0.040,0.048,0.056
            - --voltage
            - "750"
            - --cycles
            - "5"
            - --shard-from-env
            - k8s
            - --shards
            - "3"
            - --jobs
            - "1"
            - --resume
            - --out
            - /data/study-part-$(JOB_COMPLETION_INDEX).csv
          env:
            # Also set by the Job controller; spelled out so that $(…) above expands.
            - name: JOB_COMPLETION_INDEX
              valueFrom:
                fieldRef:
                  fieldPath: metadata.annotations['batch.kubernetes.io/job-completion-index']
          resources:
            requests:
              cpu: "1"
              memory: 256Mi
          volumeMounts:
            - name: studies
              mountPath: /data
      volumes:
        - name: studies
          persistentVolumeClaim:
            claimName: acmlab-studies
