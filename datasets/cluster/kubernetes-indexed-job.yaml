# Fit a lens library as a Kubernetes Indexed Job: each completion index is one shard of
# `flarefit batch` (JOB_COMPLETION_INDEX, with --shards equal to `completions`), and every
# pod writes into the same ReadWriteMany volume. Build the image with
# datasets/cluster/Containerfile, push it, set `image` below, then:
#
#   kubectl apply -f datasets/cluster/kubernetes-indexed-job.yaml
#   kubectl wait --for=condition=complete job/flarefit-library --timeout=24h
#
# Status, from any pod that mounts the volume:
#   flarefit batch status /data/library-tables --shards 8
# A failed index is retried by the Job (backoffLimitPerIndex); a retry skips every table
# and ghost range already finished. The last pod to finish a lens's ghost ranges merges
# them into its table (`flarefit batch merge /data/library-tables` does it by hand).
apiVersion: batch/v1
kind: Job
metadata:
  name: flarefit-library
spec:
  completionMode: Indexed
  completions: 8          # the shard count: keep equal to --shards below
  parallelism: 8
  backoffLimitPerIndex: 2 # Kubernetes 1.29 or later; use backoffLimit on older clusters
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: flarefit
          image: registry.example.com/flarefit:latest
          args:
            - batch
            - heliar-tronnier
            - double-gauss-angenieux
            - itoh-zoom
            - nikon-zoom
            - canon-zoom
            - --out-dir
            - /data/library-tables
            - --preset
            - reference
            - --ghost-chunk
            - "40"
            - --shards
            - "8"
          resources:
            requests:
              cpu: "8"
              memory: 4Gi
            limits:
              memory: 8Gi
          volumeMounts:
            - name: tables
              mountPath: /data
      securityContext:
        fsGroup: 1000
      volumes:
        - name: tables
          persistentVolumeClaim:
            claimName: flarefit-tables # ReadWriteMany (NFS, CephFS, ...), shared by every pod
