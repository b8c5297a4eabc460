# conbe-bridge: Foxglove WebSocket server (foxglove.websocket.v1) and the dashboard, on one port.
bind_address: 0.0.0.0      # every interface; 127.0.0.1 for this host only
bind_port: 8765            # ws://HOST:8765 (Foxglove), http://HOST:8765/ (dashboard)
client_publish: false      # the robot takes no commands from a browser unless this is true
queue_messages: 256        # per client: a slower client loses its oldest messages (counted, reported)
queue_bytes: 8388608
max_clients: 32
